// The run's metric curves, one small chart each, with a line at the time shown; a click on a
// chart moves the replay there.
import uPlot from 'uplot';

// Axis numbers in at most four or five characters: 1.5e5, 0.05, 12.
const tick = (v) => (v !== 0 && (Math.abs(v) >= 1e4 || Math.abs(v) < 1e-2)
  ? v.toExponential(1).replace('e+', 'e') : String(Number(v.toPrecision(3))));

export class MetricCharts {
  constructor(container, onSeek) {
    this.container = container;
    this.onSeek = onSeek;
    this.plots = [];
    this.time = 0;
    new ResizeObserver(() => this.resize()).observe(container);
  }

  load(run) {
    for (const p of this.plots) p.destroy();
    this.container.replaceChildren();
    this.plots = [];
    const m = run.metrics;
    if (!m || m.t.length === 0) return;
    const width = this.width();
    for (const s of m.series) {
      const values = s.values.map((v) => (v === null ? null : v));
      if (values.every((v) => v === null)) continue;
      const box = document.createElement('div');
      box.className = 'chart';
      this.container.appendChild(box);
      const plot = new uPlot({
        title: s.label,
        width, height: 150,
        legend: { show: false },
        cursor: { drag: { x: false, y: false } },
        scales: { x: { time: false } },
        axes: [{ label: run.time_label, size: 36 }, { size: 60, values: (u, splits) => splits.map(tick) }],
        series: [{}, { stroke: '#0072b2', width: 1.5, spanGaps: false }],
        hooks: { draw: [(u) => this.drawCursor(u)] },
      }, [m.t, values], box);
      plot.over.addEventListener('click', (e) => this.onSeek(plot.posToVal(e.offsetX, 'x')));
      this.plots.push(plot);
    }
  }

  // A vertical line at the time shown.
  drawCursor(u) {
    const x = u.valToPos(this.time, 'x', true);
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = '#d55e00';
    ctx.lineWidth = 2 * devicePixelRatio;
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  }

  setTime(t) {
    this.time = t;
    for (const p of this.plots) p.redraw(false);
  }

  width() { return Math.max(200, this.container.clientWidth - 8); }

  resize() {
    for (const p of this.plots) p.setSize({ width: this.width(), height: 150 });
  }
}
