// The replay page in headless Chromium (Debian's `chromium`): a recorded run loads without an
// error, the scrubber, the play button and a click on a metric chart move the drones to where
// trajectories.csv has them, a screenshot matches the expected picture within a tolerance, and
// a hemisphere page shows its drones on the sphere.
//
// node replay_test.mjs VOROSWARM WORK_DIR [--update]   (--update rewrites the expected picture)
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';
import { compareImages } from './image_compare.mjs';

const [voroswarm, work, flag] = process.argv.slice(2);
const here = dirname(fileURLToPath(import.meta.url));
const expectedPicture = join(here, 'expected_moving_target.png');
// A target circling the field: the density moves under the drones.
const scenario = join(here, '..', '..', 'examples', 'tracking', 'moving_target.yaml');
const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); };

// trajectories.csv as time → id → [x, y].
function readTrajectories(path) {
  const rows = new Map();
  for (const line of readFileSync(path, 'utf8').trim().split('\n').slice(1)) {
    const [t, id, x, y] = line.split(',').map(Number);
    if (!rows.has(t)) rows.set(t, new Map());
    rows.get(t).set(id, [x, y]);
  }
  return rows;
}

async function openPage(browser, path) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console error: ${m.text()}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(`file://${path}`);
  await page.waitForFunction(() => window.voroswarmViewer?.rendered > 0, { timeout: 30000 });
  return { page, errors };
}

// The frame shown, its time, and the drones as drawn, once the page has drawn it.
async function shown(page) {
  // The scene renders in the next animation frame after a change: two frames on, it has.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return page.evaluate(() => ({
    frame: window.voroswarmViewer.frame,
    clock: document.getElementById('clock').textContent,
    drones: window.voroswarmViewer.dronePositions(),
  }));
}

// Every drone the CSV has at time t drawn at its (x, y), and no other.
function matchesTrajectories(state, times, rows, what) {
  const t = times[state.frame], expected = rows.get(t);
  check(expected !== undefined, `${what}: frame ${state.frame} (t = ${t}) is no sample of trajectories.csv`);
  if (!expected) return;
  state.drones.forEach((p, id) => {
    const e = expected.get(id);
    check(!!p === !!e, `${what}: drone ${id} ${p ? 'drawn' : 'hidden'} at t = ${t}, but trajectories.csv ${e ? 'has' : 'lacks'} it`);
    if (p && e) check(Math.hypot(p[0] - e[0], p[1] - e[1]) < 1e-3, `${what}: drone ${id} at (${p[0]}, ${p[1]}), trajectories.csv (${e}) at t = ${t}`);
  });
}

async function planeRun(browser) {
  const dir = join(work, 'moving_target');
  execFileSync(voroswarm, ['run', scenario, '--out', dir, '--set', 'duration=30', '--html', '-q', '--overwrite']);
  const rows = readTrajectories(join(dir, 'trajectories.csv'));
  const { page, errors } = await openPage(browser, join(dir, 'run.html'));
  const times = await page.evaluate(() => JSON.parse(document.getElementById('voroswarm-replay').textContent).runs[0].t);
  check(times.length === rows.size, `the page has ${times.length} frames, trajectories.csv ${rows.size} samples`);
  matchesTrajectories(await shown(page), times, rows, 'at load');

  // The scrubber, dragged by the mouse to three quarters of its length.
  const box = await (await page.$('#scrubber')).boundingBox();
  await page.mouse.click(box.x + 0.75 * box.width, box.y + box.height / 2);
  const scrubbed = await shown(page);
  const last = times.length - 1;
  check(Math.abs(scrubbed.frame - 0.75 * last) <= 0.03 * last, `the scrubber at 3/4 shows frame ${scrubbed.frame} of ${last}`);
  check(scrubbed.clock.startsWith(`t = ${times[scrubbed.frame].toFixed(1)} s`), `the clock reads '${scrubbed.clock}'`);
  matchesTrajectories(scrubbed, times, rows, 'scrubbed');

  // A click on the first metric chart at t = 10 s.
  const chart = await page.$('#charts .u-over');
  const at10 = await page.evaluate(() => {
    const over = document.querySelector('#charts .u-over'), t = 10;
    const m = JSON.parse(document.getElementById('voroswarm-replay').textContent).runs[0].metrics.t;
    return ((t - m[0]) / (m[m.length - 1] - m[0])) * over.clientWidth;
  });
  const cb = await chart.boundingBox();
  await page.mouse.click(cb.x + at10, cb.y + cb.height / 2);
  const clicked = await shown(page);
  check(Math.abs(times[clicked.frame] - 10) < 0.5, `a click on the chart at t = 10 s shows t = ${times[clicked.frame]}`);
  matchesTrajectories(clicked, times, rows, 'chart click');

  // Play at 4x for half a second (about 2 s of the run): time moves on, the drones along.
  await page.select('#speed', '4');
  await page.click('#play');
  await new Promise((r) => setTimeout(r, 500));
  await page.click('#play');
  const played = await shown(page);
  check(played.frame > clicked.frame, `playing moved from frame ${clicked.frame} to ${played.frame}`);
  matchesTrajectories(played, times, rows, 'played');

  // The keyboard: End shows the last frame, ← the one before.
  await page.keyboard.press('End');
  check((await shown(page)).frame === last, 'End did not show the last frame');
  await page.keyboard.press('ArrowLeft');
  const stepped = await shown(page);
  check(stepped.frame === last - 1, `← after End shows frame ${stepped.frame}, not ${last - 1}`);
  matchesTrajectories(stepped, times, rows, 'stepped back');

  // The last frame against the expected picture.
  await page.evaluate((k) => window.voroswarmViewer.show(k), last);
  await shown(page);
  const view = await page.$('#view');
  const picture = await view.screenshot({ type: 'png' });
  if (flag === '--update') writeFileSync(expectedPicture, picture);
  const diff = compareImages(readFileSync(expectedPicture), picture);
  check(diff.ok, `the last frame differs from ${expectedPicture}: ${diff.why} (picture kept as ${join(work, 'last_frame.png')})`);
  if (!diff.ok) writeFileSync(join(work, 'last_frame.png'), picture);
  // The tolerance still tells frames apart: the first frame is not the picture of the last.
  await page.evaluate(() => window.voroswarmViewer.show(0));
  await shown(page);
  check(!compareImages(readFileSync(expectedPicture), await view.screenshot({ type: 'png' })).ok,
    'the first frame passes for the last: the picture comparison tells nothing apart');
  check(errors.length === 0, `the run's page reported: ${errors.join('; ')}`);
}

async function hemisphereRun(browser) {
  const dir = join(work, 'hemisphere');
  execFileSync(voroswarm, ['hemisphere', '--out', dir, '--drones', '6', '--seeds', '1', '--iterations', '8', '--html']);
  const { page, errors } = await openPage(browser, join(dir, 'hemisphere.html'));
  const runs = await page.$$eval('#run option', (o) => o.map((e) => e.textContent));
  check(runs.length === 2, `the hemisphere page offers ${runs.length} runs: ${runs}`);
  await page.select('#run', '1');
  await page.evaluate(() => window.voroswarmViewer.show(8));
  const state = await shown(page);
  check(state.frame === 8 && state.clock === 'iteration 8 / 8', `the hemisphere page shows '${state.clock}'`);
  const norms = state.drones.map((p) => Math.hypot(...p));
  check(state.drones.every((p) => p[2] >= -1e-9), 'a drone below the hemisphere');
  check(Math.max(...norms) - Math.min(...norms) < 2e-3 && norms[0] > 15 && norms[0] < 16, `drones off the sphere of 15 m: ${norms}`);
  check(errors.length === 0, `the hemisphere page reported: ${errors.join('; ')}`);
}

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  // Software WebGL, as on a machine without a GPU; root needs no sandbox.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--force-device-scale-factor=1'],
});
try {
  await planeRun(browser);
  await hemisphereRun(browser);
} finally {
  await browser.close();
}
if (failures.length) {
  for (const f of failures) console.error(`FAILED: ${f}`);
  process.exit(1);
}
console.log('replay viewer: all checks passed');
