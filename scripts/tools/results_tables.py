#!/usr/bin/python3
"""Writes the paper's Tables 3-5 beside ours into docs/results.md, from scripts/reproduce's raw
outputs. Usage: results_tables.py OUT_DIR RESULTS_MD TRIALS E2E_UNITS"""
import datetime
import json
import os
import subprocess
import sys

out, results, trials, e2e_units = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
MAPS = [("corridor", "Long corridor"), ("simple_polygon", "Simple polygon"),
        ("complex_polygon", "Complex polygon"), ("maze", "Maze")]
CONFIGS = [(6, 2), (8, 2), (8, 4), (12, 2), (12, 4), (12, 6)]
# The paper's Table 5: (successes, object travel m, robot travel m) of 200 trials.
PAPER5 = {
    "corridor": [(127, 37.47, 36.42), (143, 29.55, 28.86), (193, 26.94, 26.02),
                 (131, 27.82, 27.82), (183, 20.20, 19.75), (200, 19.93, 19.33)],
    "simple_polygon": [(196, 27.45, 27.00), (196, 22.61, 22.25), (146, 22.25, 22.39),
                       (190, 21.32, 21.11), (195, 17.15, 16.75), (191, 18.08, 17.88)],
    "complex_polygon": [(150, 59.97, 61.67), (166, 59.53, 61.10), (166, 56.72, 57.46),
                        (179, 54.33, 55.47), (177, 47.75, 48.78), (157, 56.71, 57.14)],
    "maze": [(192, 151.06, 150.05), (198, 125.18, 124.08), (135, 134.40, 133.41),
             (200, 116.70, 115.58), (200, 102.38, 101.46), (196, 98.57, 97.91)],
}
PAPER4 = {"corridor": (133, 23.59, 23.21), "simple_polygon": (0, None, None),
          "complex_polygon": (0, None, None), "maze": (0, None, None)}
PAPER3 = {6: ("100/100", 2000), 8: ("99/100", 4000), 12: ("100/100", 8000)}


def load(name):
    path = os.path.join(out, name + ".json")
    if not os.path.exists(path):  # a job not run (e.g. a Slurm array without the local steps)
        return {"failed": True}
    with open(path) as f:
        return json.load(f)


def successes(k, n):
    """k/n (r), r with two decimals or three when the third is not 0 (as the programs print)."""
    thousandths = round(1000 * k / n)
    return f"{k}/{n} ({thousandths / 1000:.2f})" if thousandths % 10 == 0 else f"{k}/{n} ({thousandths / 1000:.3f})"


def rate(d):
    if d.get("failed"):
        return "failed or not run"
    return successes(d["successes"], d["trials"])


def travel(d):
    if d.get("failed") or d["successes"] == 0:
        return "-", "-"
    return f"{d['mean_object_distance_m']:.2f} m", f"{d['mean_robot_distance_m']:.2f} m"


def paper_cell(p, n=200):
    k, o, r = p
    # The paper printed its rates with two decimals: its cells keep them.
    return f"{k}/{n} ({k / n:.2f})", "-" if o is None else f"{o:.2f} m", "-" if r is None else f"{r:.2f} m"


# The commit and day that made the outputs (scripts/reproduce writes them before its jobs), so
# tables re-written later from the same outputs still name what made them.
stamp_path = os.path.join(out, "stamp")
if os.path.exists(stamp_path):
    commit, day = (open(stamp_path).read().split() + ["unknown", "unknown"])[:2]
else:
    commit = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    day = str(datetime.date.today())
lines = [
    "<!-- reproduce:begin (written by scripts/reproduce; do not edit by hand) -->",
    f"## The paper's tables, reproduced (`scripts/reproduce`, {day}, commit {commit})",
    "",
    f"{trials} trials per row, seed 1. Our rows come from the commands in `scripts/reproduce`;",
    "the raw summaries are in `out/reproduce/`.",
    "",
    "### Table 3: training in the SLE",
    "",
    "| SLE | paper: success | paper: episodes | ours: success (fresh seeds) | ours: 1,000 fresh | ours: episodes the learner saw | ours: wall time | scripted pusher | ours, every start | scripted, every start |",
    "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
]
for s in (6, 8, 12):
    with open(f"models/sle{s}/model.json") as f:
        meta = json.load(f)
    ev = load(f"table3_sle{s}")
    eg = load(f"table3_sle{s}_1000")
    sc = load(f"table3_scripted{s}")
    tr = meta["training"]
    ea = load(f"table3_sle{s}_all")
    sa = load(f"table3_scripted{s}_all")
    # Every episode the learner saw: its own, and the scripted pusher's demonstrations.
    seen = f"{tr['episodes']:,}"
    if meta.get("goal_chain", 1) > 1:
        seen += f" (chains of {meta['goal_chain']} goals)"
    demos = meta.get("config", {}).get("demo_episodes", 0)
    if demos:
        seen = (f"{tr['episodes'] + demos}: {tr['episodes']} own + {demos} demonstrated, "
                f"{tr['takeovers']} take-overs")
    lines.append(f"| {s} m | {PAPER3[s][0]} | {PAPER3[s][1]} | {ev['successes']}/{ev['trials']} | "
                 f"{eg['successes']}/{eg['trials']} | {seen} | {tr['wall_s'] / 60:.1f} min | {sc['successes']}/{sc['trials']} | "
                 f"{ea['successes']}/{ea['trials']} | {sa['successes']}/{sa['trials']} |")
lines += ["", "Ours: `tsdtrain --eval models/sleL --sle L --trials 100 --seed 2023` (episodes the",
          "training never saw; one goal per episode, as the paper's SLE), the model acting greedily as it",
          "records (`act_epsilon` 0); \"1,000 fresh\": the same with `--trials 1000`; episodes and wall time",
          "from the model's `model.json`. The models learned by reinforcement alone (`--preset rl",
          "--goal-chain 3`: hindsight replay, chains of three goals; no demonstrations, no pre-training,",
          "no take-over, no scripted pusher; `models/README.md`); the paper's column counts plain DQN",
          "episodes of one goal. The pallet starts with",
          "its footprint at least 0.506 m from the walls, so the robot can drive round it; \"every",
          "start\" (`tsdsim --start-gap 0.05`) lets it start against a wall, where some starts can",
          "only be reached through a slot narrower than the robot (`docs/paper-mapping.md`).", "",
          "### Table 4: end-to-end DQN (no sub-goals)", "",
          f"Trained with `tsdtrain --map MAP --end-to-end --max-units {e2e_units}` ({e2e_units * 100} "
          "episodes of up to 3,000 steps), evaluated by `tsdtransport MAP --end-to-end --no-recovery`.",
          "`scripts/reproduce` trains these models itself (`out/reproduce/e2e_MAP`, seed 1), so the table",
          "re-runs from one command. The end-to-end agent observes what the SLE agent does (eqs. 2–3: the",
          "pallet and the final goal, relative to the robot) and nothing of the walls, so it can only",
          "push towards the goal in a straight line: where the route must turn round a wall (every map",
          "but the corridor, where the straight line from start to goal keeps at least 1.0 m from every wall)",
          "it pushes the pallet into that wall.",
          "",
          "| environment | paper: success | paper: object / robot travel | ours: success | ours: object / robot travel |",
          "| --- | --- | --- | --- | --- |"]
for key, title in MAPS:
    d = load(f"t4_{key}")
    pr, po, prr = paper_cell(PAPER4[key])
    o, r = travel(d)
    lines.append(f"| {title} | {pr} | {po} / {prr} | {rate(d)} | {o} / {r} |")
lines += ["", "### Table 5: transport via sub-goals", "",
          "\"as the paper\": `--method paper --turn-room 0 --no-recovery --lookahead 0 --act-epsilon 0`",
          "(Algorithms 2-5: the paper's sub-goals, each shown to the model as its goal, the model acting",
          "greedily, each leg running to its 1,000-step limit). \"ours\": `tsdtransport`'s defaults — the",
          "same midpoints with every turn moved to give the robot 0.5 m more room round the pallet",
          "(`--turn-room 0.5`; the route also keeps that room along every leg where the paper's",
          "midpoints connect with it, not in the maze), recovery when a leg fails (after 400 steps without 0.1 m of progress, or",
          "at the step limit: back off, turn a random amount — or forward, when reversing is blocked —",
          "re-plan from the pallet; at most 3 times per leg), pursuit of the route (`--lookahead 1.5",
          "--lookahead-gain 1`: the model is shown a goal 1.5 m ahead of the pallet along the route,",
          "moved back towards the route by the pallet's distance from it, instead of each sub-goal), the",
          "model acting greedily as it records. The robot starts anywhere free within 1.5 m of the",
          "pallet's edge (`--robot-start near`, the default); \"as the paper, behind\" is \"as the paper\"",
          "with the robot starting only on the pallet's side away from the first sub-goal",
          "(`--robot-start behind`; the paper does not say where its robot starts).",
          "", "| environment | SLE | L_max^w | paper: success | paper: object / robot | as the paper: success | as the paper: object / robot | as the paper, behind: success | ours: success | ours: object / robot |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
for key, title in MAPS:
    for i, (s, l) in enumerate(CONFIGS):
        pr, po, prr = paper_cell(PAPER5[key][i])
        a = load(f"t5_{key}_paper_{s}_{l}")
        b = load(f"t5_{key}_ours_{s}_{l}")
        c = load(f"t5_{key}_behind_{s}_{l}")
        ao, ar = travel(a)
        bo, br = travel(b)
        lines.append(f"| {title} | {s} m | {l} m | {pr} | {po} / {prr} | {rate(a)} | {ao} / {ar} | "
                     f"{rate(c)} | {rate(b)} | {bo} / {br} |")
lines += ["", "The scripted pusher on the same sub-goals (`--policy scripted --method paper --lookahead 0`,",
          "recovery on):",
          "", "| environment | L_max^w | success | object / robot |", "| --- | --- | --- | --- |"]
for key, title in MAPS:
    for l in (2, 4):
        d = load(f"t5_{key}_scripted_{l}")
        o, r = travel(d)
        lines.append(f"| {title} | {l} m | {rate(d)} | {o} / {r} |")
lines += ["", "What each of our changes does alone (12 m model, L_max 2 m, `--method paper`; random",
          "actions: `--act-epsilon 0.03`); \"ours without pursuit\" is `--lookahead 0`, the defaults",
          "before pursuit:", "",
          "| environment | none (as the paper) | random actions only | turn room only | recovery only | pursuit only | ours without pursuit | ours (turn room, recovery, pursuit; greedy) | ours and random actions |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
for key, title in MAPS:
    cells = [rate(load(f"t5_{key}_paper_12_2")), rate(load(f"abl_{key}_eps_only")),
             rate(load(f"abl_{key}_room_only")), rate(load(f"abl_{key}_recovery_only")),
             rate(load(f"abl_{key}_pursuit_only")), rate(load(f"abl_{key}_no_pursuit")),
             rate(load(f"t5_{key}_ours_12_2")), rate(load(f"abl_{key}_all"))]
    lines.append(f"| {title} | " + " | ".join(cells) + " |")
def speed(d):
    if d.get("failed") or d["successes"] == 0 or not d["mean_time_s"]:
        return "-"
    return f"{d['mean_object_distance_m'] / d['mean_time_s']:.3f} m/s"


def ratio(d):
    if d.get("failed") or d["successes"] == 0 or not d["mean_object_distance_m"]:
        return "-"
    return f"{d['mean_robot_distance_m'] / d['mean_object_distance_m']:.2f}"


lines += ["", "### Motion: pursuit against sub-goals", "",
          "The shipped `models/sle12` with `tsdtransport`'s defaults (turn room, recovery), pushing to",
          "each sub-goal (`--lookahead 0`, L_max 2 m: the defaults before 2026-12-18) and pursuing the",
          "route (L_max 2 m, and 4 m: the defaults since). Robot / object: the robot's travel over the",
          "pallet's; pallet speed: the pallet's travel over the time; approach: the robot's travel before",
          "the pallet first moves; still: its travel later while the pallet stands still (moves less",
          "than 5 mm in a control step); all means over successful trials.", "",
          "| environment | sub-goals, 2 m: success | robot / object | pallet speed | approach / still | pursuit, 2 m: success | robot / object | pallet speed | pursuit, 4 m: success | robot / object | pallet speed | approach / still |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
def split(d):
    if d.get("failed") or d["successes"] == 0 or "mean_robot_approach_m" not in d:
        return "-"
    return f"{d['mean_robot_approach_m']:.2f} m / {d['mean_robot_still_m']:.2f} m"


for key, title in MAPS:
    a = load(f"abl_{key}_no_pursuit")
    b = load(f"t5_{key}_ours_12_2")
    c = load(f"t5_{key}_ours_12_4")
    lines.append(f"| {title} | {rate(a)} | {ratio(a)} | {speed(a)} | {split(a)} | {rate(b)} | {ratio(b)} | "
                 f"{speed(b)} | {rate(c)} | {ratio(c)} | {speed(c)} | {split(c)} |")
lines += ["", "### The demonstrations model in transport", "",
          "The shipped `models/sle12` (reinforcement learning alone, greedy) beside the model of the fast",
          "preset that was the default before 2026-12-18 (`tsdtrain --sle 12 --out out/reproduce/demo_sle12",
          "--seed 1`: the scripted pusher's demonstrations, pre-training and take-overs; it records 3 %",
          "random actions). \"as the paper\" as above, both greedy; \"ours\" `tsdtransport`'s defaults at",
          "L_max 2 m, each model acting as it records. Pallet speed: the pallet's travel over the time,",
          "over successful trials.", "",
          "| environment | L_max^w | paper: success | as the paper: `sle12` | as the paper: demonstrations | `sle12`: object / robot | `sle12`: pallet speed | demonstrations: pallet speed |",
          "| --- | --- | --- | --- | --- | --- | --- | --- |"]
for key, title in MAPS:
    for l in (2, 4):
        pr, _, _ = paper_cell(PAPER5[key][CONFIGS.index((12, l))])
        a = load(f"t5_{key}_paper_12_{l}")
        b = load(f"demo_{key}_paper_12_{l}")
        ao, ar = travel(a)
        lines.append(f"| {title} | {l} m | {pr} | {rate(a)} | {rate(b)} | {ao} / {ar} | {speed(a)} | {speed(b)} |")
lines += ["", "| environment | ours: `sle12` | ours: demonstrations | `sle12`: object / robot | `sle12`: pallet speed | demonstrations: object / robot | demonstrations: pallet speed |",
          "| --- | --- | --- | --- | --- | --- | --- |"]
for key, title in MAPS:
    a = load(f"t5_{key}_ours_12_2")
    b = load(f"demo_{key}_ours_12_2")
    ao, ar = travel(a)
    bo, br = travel(b)
    lines.append(f"| {title} | {rate(a)} | {rate(b)} | {ao} / {ar} | {speed(a)} | {bo} / {br} | {speed(b)} |")
lines += ["", "### Maps never tuned on (generated by `build/tests/make_maps`)", "",
          "`tsdtransport`'s defaults (`--method paper`, falling back to `auto` where the midpoint graph",
          "does not connect; turn room; recovery; pursuit), the scripted pusher on sub-goals",
          "(`--lookahead 0`).", "",
          "| map | policy | L_max^w | success | object / robot |", "| --- | --- | --- | --- | --- |"]
for key in ("spiral", "zigzag", "pillared_room"):
    for s, l in ((8, 2), (8, 4), (12, 2), (12, 4)):
        d = load(f"unseen_{key}_{s}_{l}")
        o, r = travel(d)
        lines.append(f"| {key} | {s} m model | {l} m | {rate(d)} | {o} / {r} |")
    d = load(f"unseen_{key}_scripted")
    o, r = travel(d)
    lines.append(f"| {key} | scripted | 2 m | {rate(d)} | {o} / {r} |")
lines += ["", "### A ROS occupancy grid: the warehouse", "",
          "`maps/warehouse.yaml` (`docs/maps.md`: a SLAM-like 0.05 m grid, about 52 m from the loading bay",
          "to the far corner). `tsdtransport`'s defaults (the paper's midpoints do not connect there, so",
          "`auto`; L_max 4 m; turn room, recovery, pursuit) with each shipped model; as the paper",
          "(`--method paper --turn-room 0 --no-recovery --lookahead 0`: no route, exit 1); the scripted",
          "pusher on sub-goals. Pallet speed: the pallet's travel over the time, over successful trials.", "",
          "| policy | success | object / robot | robot / object | pallet speed |", "| --- | --- | --- | --- | --- |"]
for name, title in (("grid_warehouse_6", "`sle6`, defaults"), ("grid_warehouse_8", "`sle8`, defaults"),
                    ("grid_warehouse_12", "`sle12`, defaults"),
                    ("grid_warehouse_paper_12_4", "`sle12`, as the paper (L_max 4 m)"),
                    ("grid_warehouse_scripted", "scripted, sub-goals")):
    d = load(name)
    o, r = travel(d)
    cell = "no route (the paper's midpoint graph does not connect)" if d.get("failed") and "paper" in name else rate(d)
    lines.append(f"| {title} | {cell} | {o} / {r} | {ratio(d)} | {speed(d)} |")
lines.append("<!-- reproduce:end -->")
block = "\n".join(lines) + "\n"

text = open(results).read() if os.path.exists(results) else "# Results\n"
begin, end = text.find("<!-- reproduce:begin"), text.find("<!-- reproduce:end -->")
if begin >= 0 and end >= 0:
    text = text[:begin] + block + text[end + len("<!-- reproduce:end -->\n"):]
else:
    text = text.rstrip("\n") + "\n\n" + block
tmp = results + ".tmp"
with open(tmp, "w") as f:
    f.write(text)
os.replace(tmp, results)
