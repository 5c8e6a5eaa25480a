#!/usr/bin/python3
"""The DQN update of tsd's presets, in PyTorch's CPU build, for a side-by-side with tsdbench.

Times what BM_DqnUpdate (the fast preset: 3 x 256 ReLU, batch 64, Double DQN, Huber loss,
Adam at 5e-4) and BM_DqnUpdatePaper (Table 2: 4 x 256, batch 512, one-step DQN target,
squared loss, Adam at 1e-3) time: the target network's forward pass on s' (and, Double DQN, the
active network's), the active network's forward and backward on s, one Adam step. float32,
one thread. Optional and outside the build and the tests; a benchmark tool, never a dependency.

Install (Debian 12):  apt-get install python3-torch libopenblas0-pthread
Run:                  OPENBLAS_NUM_THREADS=1 /usr/bin/python3 bench/peers/torch_dqn.py [--seconds S]
Prints one line per preset: updates/s and ms per update (median of 5 timed rounds).
"""
import argparse
import os
import statistics
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
try:
    import torch
except ImportError:
    sys.exit("torch_dqn.py: PyTorch is missing (apt-get install python3-torch libopenblas0-pthread)")

PRESETS = {
    # name: (hidden layers, batch, double DQN, Huber, learning rate) as learning/src/presets.cpp
    "fast (BM_DqnUpdate)": ([256, 256, 256], 64, True, True, 5e-4),
    "paper (BM_DqnUpdatePaper)": ([256, 256, 256, 256], 512, False, False, 1e-3),
}
OBS, ACTIONS, GAMMA = 18, 8, 0.99


def network(hidden):
    layers, width = [], OBS
    for h in hidden:
        layers += [torch.nn.Linear(width, h), torch.nn.ReLU()]
        width = h
    layers.append(torch.nn.Linear(width, ACTIONS))
    return torch.nn.Sequential(*layers)


def bench(hidden, batch, double_dqn, huber, lr, seconds):
    torch.manual_seed(1)
    active, target = network(hidden), network(hidden)
    target.load_state_dict(active.state_dict())
    opt = torch.optim.Adam(active.parameters(), lr=lr)
    s = torch.rand(batch, OBS) * 2 - 1
    s2 = torch.rand(batch, OBS) * 2 - 1
    a = torch.randint(0, ACTIONS, (batch,))
    r = torch.full((batch,), 0.01)
    d = torch.full((batch,), GAMMA)
    loss_fn = torch.nn.SmoothL1Loss() if huber else torch.nn.MSELoss()

    def update():
        with torch.no_grad():
            q2 = target(s2)
            if double_dqn:
                best = active(s2).argmax(dim=1, keepdim=True)
                nxt = q2.gather(1, best).squeeze(1)
            else:
                nxt = q2.max(dim=1).values
            y = r + d * nxt
        q = active(s).gather(1, a.unsqueeze(1)).squeeze(1)
        loss = loss_fn(q, y)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()

    for _ in range(20):
        update()
    rounds = []
    for _ in range(5):
        n, t0 = 0, time.perf_counter()
        while time.perf_counter() - t0 < seconds / 5:
            update()
            n += 1
        rounds.append(n / (time.perf_counter() - t0))
    return statistics.median(rounds)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=10.0, help="timed seconds per preset")
    args = p.parse_args()
    torch.set_num_threads(1)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} thread(s)")
    for name, cfg in PRESETS.items():
        ups = bench(*cfg, args.seconds)
        print(f"{name}: {ups:.1f} updates/s, {1000 / ups:.3f} ms per update")


if __name__ == "__main__":
    main()
