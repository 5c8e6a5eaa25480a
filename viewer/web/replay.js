// tsd replay page: draws a map, its route and, for runs, replays the recorded trials.
// Plain DOM and SVG, no library; the data is the JSON in <script id="tsd-data">.
// Query parameters: trial=INDEX (a trial of the page), t=SECONDS (show that moment, paused),
// speed=X (1..100), paused=1, hover=K (show sub-goal K's tooltip, as when hovered).
'use strict';

(function () {
  const body = document.body;
  const errors = [];
  function report(message) {
    errors.push(String(message));
    body.dataset.errors = String(errors.length);
    const box = document.getElementById('errors');
    if (box) {
      box.hidden = false;
      box.textContent = errors.join('\n');
    }
  }
  window.addEventListener('error', (e) => report(e.message));
  window.addEventListener('unhandledrejection', (e) => report(e.reason));
  const consoleError = console.error.bind(console);
  console.error = (...args) => { report(args.join(' ')); consoleError(...args); };

  const data = JSON.parse(document.getElementById('tsd-data').textContent);
  const query = new URLSearchParams(window.location.search);
  const NS = 'http://www.w3.org/2000/svg';
  const svg = document.getElementById('view');
  const trials = data.trials || [];
  body.dataset.kind = data.kind;
  body.dataset.trials = String(trials.length);

  function el(name, attrs, parent) {
    const e = document.createElementNS(NS, name);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }
  // World (x, y up) to SVG (y down): y is negated everywhere.
  const pt = (p) => `${p[0]},${-p[1]}`;
  const ringPath = (ring) => 'M' + ring.map(pt).join('L') + 'Z';
  const fmt = (x, d) => Number(x).toFixed(d === undefined ? 2 : d);

  // ---- extent and layers -------------------------------------------------------------------
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const part of data.map) {
    for (const p of part.outer) {
      minX = Math.min(minX, p[0]); maxX = Math.max(maxX, p[0]);
      minY = Math.min(minY, p[1]); maxY = Math.max(maxY, p[1]);
    }
  }
  const span = Math.max(maxX - minX, maxY - minY, 1e-6);
  const pad = 0.04 * span;
  const home = [minX - pad, -maxY - pad, maxX - minX + 2 * pad, maxY - minY + 2 * pad];
  let box = home.slice();
  function applyBox() { svg.setAttribute('viewBox', box.join(' ')); }
  applyBox();
  const unit = span / 100;  // strokes, marks and text scale with the map
  svg.style.setProperty('--u', `${unit}px`);  // px are user units inside the SVG

  el('rect', { x: home[0], y: home[1], width: home[2], height: home[3], class: 'obstacle' }, svg);
  const free = el('path', { class: 'free', 'fill-rule': 'evenodd' }, svg);
  free.setAttribute('d', data.map.map((p) => [p.outer, ...p.holes].map(ringPath).join('')).join(''));
  const routeLayer = el('g', { id: 'route' }, svg);
  const trailLayer = el('g', { id: 'trails' }, svg);
  const markLayer = el('g', { id: 'marks' }, svg);
  const bodyLayer = el('g', { id: 'bodies' }, svg);

  // ---- route and sub-goals -----------------------------------------------------------------
  const tip = document.getElementById('tooltip');
  let subgoalMarks = [];
  function drawRoute(start, subgoals) {
    routeLayer.textContent = '';
    subgoalMarks = [];
    if (!subgoals.length) return;
    el('polyline', { class: 'route', points: [start, ...subgoals].map(pt).join(' ') }, routeLayer);
    el('circle', { class: 'start', cx: start[0], cy: -start[1], r: 0.9 * unit }, routeLayer);
    subgoals.forEach((g, k) => {
      const from = k === 0 ? start : subgoals[k - 1];
      const leg = Math.hypot(g[0] - from[0], g[1] - from[1]);
      const c = el('circle', { class: 'subgoal', cx: g[0], cy: -g[1], r: 0.7 * unit,
                               'data-index': k + 1 }, routeLayer);
      const label = el('text', { class: 'label', x: g[0] + unit, y: -g[1] - unit }, routeLayer);
      label.textContent = String(k + 1);
      const text = `sub-goal ${k + 1} of ${subgoals.length} (GeoJSON index ${k}): ` +
                   `(${fmt(g[0])}, ${fmt(g[1])}) m, ` +
                   `leg ${fmt(leg)} m from ${k === 0 ? 'the start' : 'sub-goal ' + k}`;
      c.addEventListener('mouseenter', () => showTip(c, text));
      c.addEventListener('mouseleave', () => { tip.hidden = true; });
      subgoalMarks.push({ circle: c, text });
    });
  }
  function showTip(circle, text) {
    tip.textContent = text;
    tip.hidden = false;
    // #tooltip is placed in #stage, which it is positioned against.
    const r = circle.getBoundingClientRect();
    const stage = tip.parentElement.getBoundingClientRect();
    tip.style.left = `${r.right - stage.left + 6}px`;
    tip.style.top = `${r.top - stage.top - 6}px`;
    tip.dataset.index = circle.dataset.index;
  }

  // ---- scale bar and legend ----------------------------------------------------------------
  // With preserveAspectRatio meet the view box fits the larger of its two ratios.
  function metresPerPixel() {
    return Math.max(box[2] / svg.clientWidth, box[3] / svg.clientHeight);
  }
  // The world point (in SVG user units) under a pointer event.
  function userPoint(e) {
    const m = svg.getScreenCTM().inverse();
    return new DOMPoint(e.clientX, e.clientY).matrixTransform(m);
  }
  function drawScale() {
    const bar = document.getElementById('scale');
    const perPixel = metresPerPixel();
    const want = 120 * perPixel;
    const pow = Math.pow(10, Math.floor(Math.log10(want)));
    const len = [1, 2, 5, 10].map((m) => m * pow).filter((m) => m <= want).pop() || pow;
    bar.querySelector('.bar').style.width = `${len / perPixel}px`;
    bar.querySelector('.text').textContent = `${len >= 1 ? len : len.toPrecision(1)} m`;
  }

  // ---- pan and zoom ------------------------------------------------------------------------
  let drag = null;
  svg.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, box: box.slice() };
    svg.setPointerCapture(e.pointerId);
  });
  svg.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const s = metresPerPixel();
    box[0] = drag.box[0] - (e.clientX - drag.x) * s;
    box[1] = drag.box[1] - (e.clientY - drag.y) * s;
    applyBox();
  });
  svg.addEventListener('pointerup', () => { drag = null; });
  svg.addEventListener('wheel', (e) => {
    e.preventDefault();
    const f = Math.exp(0.0015 * e.deltaY);
    const p = userPoint(e);  // stays under the pointer
    box = [p.x - (p.x - box[0]) * f, p.y - (p.y - box[1]) * f, box[2] * f, box[3] * f];
    applyBox();
    drawScale();
  }, { passive: false });
  document.getElementById('home').addEventListener('click', () => {
    box = home.slice();
    applyBox();
    drawScale();
  });

  // ---- bodies ------------------------------------------------------------------------------
  function rectangle(cls, size) {
    const g = el('g', { class: cls }, bodyLayer);
    el('rect', { x: -size[0] / 2, y: -size[1] / 2, width: size[0], height: size[1] }, g);
    el('line', { x1: 0, y1: 0, x2: 0.5 * size[0], y2: 0 }, g);  // heading
    return g;
  }
  function place(g, x, y, theta) {
    // SVG's y is the world's negated, so a counter-clockwise heading turns the other way.
    g.setAttribute('transform', `translate(${x},${-y}) rotate(${-theta * 180 / Math.PI})`);
    g.dataset.x = fmt(x, 3);
    g.dataset.y = fmt(y, 3);
    g.dataset.theta = fmt(theta, 3);
  }

  document.getElementById('title').textContent = data.title;
  document.getElementById('command').textContent = data.command;
  document.getElementById('summary').textContent = data.summary.join('\n');

  if (data.kind === 'plan' || !trials.length) {
    drawRoute(data.route[0] || [0, 0], data.route.slice(1));
    // Where the route plans the pallet's heading (--method footprint): its rectangle there.
    (data.headings || []).forEach((h, k) => {
      if (h === null) return;  // none planned there (where the disc fits)
      const g = rectangle('planned', data.pallet);
      const p = data.route[k + 1];
      place(g, p[0], p[1], h);
    });
    document.getElementById('player').hidden = true;
    if (data.goal) {
      el('circle', { class: 'goal', cx: data.goal[0], cy: -data.goal[1], r: 1.1 * unit }, markLayer);
    }
    finish();
    return;
  }

  // ---- replay ------------------------------------------------------------------------------
  const pallet = rectangle('pallet', data.pallet);
  pallet.id = 'pallet';
  const robot = rectangle('robot', data.robot);
  robot.id = 'robot';
  const palletTrail = el('polyline', { class: 'trail pallet-trail' }, trailLayer);
  const robotTrail = el('polyline', { class: 'trail robot-trail' }, trailLayer);
  const picker = document.getElementById('trial');
  const slider = document.getElementById('slider');
  const clock = document.getElementById('clock');
  const playButton = document.getElementById('play');
  const speedPick = document.getElementById('speed');
  let trial = null;
  let frame = 0;
  let playing = false;
  let simTime = 0;  // s, the time shown
  let lastTick = null;
  body.dataset.playing = '0';

  trials.forEach((tr, i) => {
    const o = document.createElement('option');
    o.value = String(i);
    let text = `trial ${tr.index}: `;
    if (tr.success) {
      text += `success in ${tr.steps} steps`;
    } else {
      text += `FAILED, ${tr.ending} at step ${tr.steps}`;
      if (data.kind !== 'sim') text += ` (leg ${tr.legs_done + 1} of ${tr.subgoals.length})`;
    }
    if (tr.recoveries.length) text += `, ${tr.recoveries.length} recoveries`;
    o.textContent = text;
    picker.appendChild(o);
  });

  function timeOf(f) { return trial.step[f] * data.dt; }
  function frameAt(t) {
    // The last kept pose at or before t.
    let lo = 0, hi = trial.step.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (timeOf(mid) <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function choose(i) {
    trial = trials[i];
    picker.value = String(i);
    body.dataset.trial = String(trial.index);
    slider.max = String(trial.step.length - 1);
    // A sim episode starts wherever the pallet was placed; a transport trial at the route's start.
    drawRoute(data.kind === 'sim' ? [trial.pallet[0], trial.pallet[1]] : data.start, trial.subgoals);
    markLayer.textContent = '';
    for (const s of trial.recoveries) {
      const f = frameAt(s * data.dt);
      const x = trial.pallet[3 * f], y = trial.pallet[3 * f + 1];
      el('path', { class: 'recovery', d: `M${x - unit},${-y - unit}l${2 * unit},${2 * unit}` +
                   `m0,${-2 * unit}l${-2 * unit},${2 * unit}` }, markLayer);
    }
    if (!trial.success) {
      const f = trial.step.length - 1;
      el('circle', { class: 'failure', cx: trial.pallet[3 * f], cy: -trial.pallet[3 * f + 1],
                     r: 2 * unit }, markLayer);
    }
    show(0);
  }

  function show(f) {
    frame = Math.max(0, Math.min(f, trial.step.length - 1));
    simTime = timeOf(frame);
    const p = trial.pallet, r = trial.robot;
    place(pallet, p[3 * frame], p[3 * frame + 1], p[3 * frame + 2]);
    place(robot, r[3 * frame], r[3 * frame + 1], r[3 * frame + 2]);
    const trailOf = (a) => {
      const out = [];
      for (let i = 0; i <= frame; ++i) out.push(`${a[3 * i]},${-a[3 * i + 1]}`);
      return out.join(' ');
    };
    palletTrail.setAttribute('points', trailOf(p));
    robotTrail.setAttribute('points', trailOf(r));
    const leg = trial.leg[frame];
    subgoalMarks.forEach((m, k) => m.circle.classList.toggle('current', k === leg));
    subgoalMarks.forEach((m, k) => m.circle.classList.toggle('done', k < leg));
    slider.value = String(frame);
    body.dataset.frame = String(frame);
    body.dataset.t = fmt(simTime, 3);
    const end = timeOf(trial.step.length - 1);
    clock.textContent = `t ${fmt(simTime, 1)} / ${fmt(end, 1)} s · step ${trial.step[frame]} / ` +
                        `${trial.steps} · sub-goal ${Math.min(leg + 1, trial.subgoals.length)} of ` +
                        `${trial.subgoals.length}`;
  }

  let loop = 0;  // the animation frame requested, 0: none
  function setPlaying(on) {
    playing = on && frame < trial.step.length - 1;
    playButton.textContent = playing ? 'pause' : 'play';
    body.dataset.playing = playing ? '1' : '0';
    lastTick = null;
    if (playing && !loop) loop = requestAnimationFrame(tick);
  }
  function tick(now) {
    loop = 0;
    if (!playing) return;
    if (lastTick !== null) {
      simTime += (now - lastTick) / 1000 * Number(speedPick.value);
      const f = frameAt(simTime);
      const t = simTime;
      show(f);
      simTime = t;  // keep the fraction between kept poses
      if (f >= trial.step.length - 1) { setPlaying(false); return; }
    }
    lastTick = now;
    loop = requestAnimationFrame(tick);
  }

  picker.addEventListener('change', () => { choose(Number(picker.value)); setPlaying(true); });
  slider.addEventListener('input', () => { setPlaying(false); show(Number(slider.value)); });
  playButton.addEventListener('click', () => {
    if (!playing && frame >= trial.step.length - 1) show(0);
    setPlaying(!playing);
  });
  document.getElementById('back').addEventListener('click', () => { setPlaying(false); show(frame - 1); });
  document.getElementById('forward').addEventListener('click', () => { setPlaying(false); show(frame + 1); });
  document.addEventListener('keydown', (e) => {
    if (['SELECT', 'INPUT', 'BUTTON'].includes(e.target.tagName)) return;  // they have their own
    if (e.key === ' ') { e.preventDefault(); playButton.click(); }
    if (e.key === 'ArrowLeft') { setPlaying(false); show(frame - 1); }
    if (e.key === 'ArrowRight') { setPlaying(false); show(frame + 1); }
  });

  let first = 0;
  if (query.has('trial')) {
    first = trials.findIndex((tr) => String(tr.index) === query.get('trial'));
    if (first < 0) report(`no trial ${query.get('trial')} in this page`);
    first = Math.max(first, 0);
  }
  if (query.has('speed')) {
    // The listed speed nearest the one asked for.
    const want = Number(query.get('speed'));
    const speeds = Array.from(speedPick.options, (o) => Number(o.value));
    if (!(want > 0)) report(`speed=${query.get('speed')} is not a speed (1 to 100)`);
    else speedPick.value = String(speeds.reduce((a, b) => Math.abs(b - want) < Math.abs(a - want) ? b : a));
  }
  choose(first);
  if (query.has('t')) {
    show(frameAt(Number(query.get('t'))));
  } else if (query.get('paused') !== '1') {
    setPlaying(true);
  }
  finish();

  function finish() {
    drawScale();
    window.addEventListener('resize', drawScale);
    if (query.has('hover')) {
      const k = Number(query.get('hover'));
      if (subgoalMarks[k - 1]) showTip(subgoalMarks[k - 1].circle, subgoalMarks[k - 1].text);
      else report(`no sub-goal ${k}`);
    }
    body.dataset.ready = '1';
  }
})();
