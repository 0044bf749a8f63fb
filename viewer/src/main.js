// The replay page: reads the run data voroswarm embedded (a JSON script element), shows one run
// at a time, and plays it: play / pause, a scrubber over the frames, the playback speed, and the
// metric curves linked to the time shown. docs/viewer.md describes the data.
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { ReplayScene } from './scene.js';
import { MetricCharts } from './charts.js';

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16, 32];

function element(tag, props = {}, ...children) {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
}

class Viewer {
  constructor(replay) {
    this.replay = replay;
    const runs = element('select', { id: 'run', title: 'Run' });
    replay.runs.forEach((r, i) => runs.append(element('option', { value: i, textContent: r.name })));
    runs.hidden = replay.runs.length < 2;
    runs.onchange = () => this.select(Number(runs.value));
    this.play = element('button', { id: 'play', textContent: '▶', title: 'Play / pause (space); ← → a frame, with shift a tenth; Home, End' });
    this.play.onclick = () => this.toggle();
    this.scrubber = element('input', { id: 'scrubber', type: 'range', min: 0, value: 0, step: 1 });
    this.scrubber.oninput = () => this.show(Number(this.scrubber.value));
    this.speed = element('select', { id: 'speed', title: 'Playback speed' });
    for (const s of SPEEDS) this.speed.append(element('option', { value: s, textContent: `${s}×`, selected: s === 1 }));
    this.clock = element('span', { id: 'clock' });
    const view = element('div', { id: 'view' }), charts = element('div', { id: 'charts' });
    document.body.append(
      element('header', {}, element('h1', { textContent: replay.title }), runs),
      element('main', {}, view, charts),
      element('footer', {}, this.play, this.scrubber, this.speed, this.clock));
    this.scene = new ReplayScene(view);
    this.charts = new MetricCharts(charts, (t) => this.seek(t));
    // Space plays and pauses; the arrows step a frame (with shift, a tenth of the run); Home, End.
    document.addEventListener('keydown', (e) => {
      if (e.target.tagName === 'SELECT') return;
      const last = this.run.t.length - 1, big = Math.max(1, Math.round(last / 10));
      const to = { ArrowRight: this.frame + (e.shiftKey ? big : 1), ArrowLeft: this.frame - (e.shiftKey ? big : 1), Home: 0, End: last }[e.code];
      if (e.code === 'Space') e.preventDefault(), this.toggle();
      else if (to !== undefined) e.preventDefault(), this.pause(), this.show(to);
    });
    this.select(0);
  }

  select(index) {
    this.pause();
    this.run = this.replay.runs[index];
    this.scene.load(this.run);
    this.charts.load(this.run);
    this.scrubber.max = this.run.t.length - 1;
    this.show(0);
  }

  show(k) {
    k = Math.min(Math.max(Math.round(k), 0), this.run.t.length - 1);
    this.frame = k;
    this.scrubber.value = k;
    const t = this.run.t[k], end = this.run.t[this.run.t.length - 1];
    this.clock.textContent = this.run.surface === 'hemisphere' ? `iteration ${t} / ${end}` : `t = ${t.toFixed(1)} s / ${end} s`;
    this.scene.show(k);
    this.charts.setTime(t);
  }

  // The last frame at or before time t.
  seek(t) {
    const times = this.run.t;
    let lo = 0, hi = times.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid - 1;
    }
    this.show(lo);
  }

  toggle() { this.playing ? this.pause() : this.start(); }

  pause() {
    this.playing = false;
    this.play.textContent = '▶';
  }

  // Plays in the run's own time scaled by the speed; iterations of a hemisphere run go at 2 a second.
  start() {
    const times = this.run.t;
    if (this.frame >= times.length - 1) this.show(0);
    this.playing = true;
    this.play.textContent = '⏸';
    const perSecond = this.run.surface === 'hemisphere' ? 2 : 1;
    let clock = times[this.frame], last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      clock += ((now - last) / 1000) * perSecond * Number(this.speed.value);
      last = now;
      if (clock >= times[times.length - 1]) return this.show(times.length - 1), this.pause();
      this.seek(clock);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }
}

const replay = JSON.parse(document.getElementById('voroswarm-replay').textContent);
const viewer = new Viewer(replay);

// For scripts and tests: the frame shown, moving it, and the drones as drawn.
window.voroswarmViewer = {
  get frame() { return viewer.frame; },
  get rendered() { return viewer.scene.rendered ?? 0; },
  show: (k) => viewer.show(k),
  select: (i) => viewer.select(i),
  dronePositions: () => viewer.scene.dronePositions(),
};
