// The replay page in a real browser: Debian's Chromium, headless, driven by playwright-core.
// Each test makes its page with the release `scenario` binary (`cargo build --release` first;
// SCENARIO_BIN overrides the path, CHROMIUM the browser) and reads the same run's CSV.
//
//   cd replay && npm ci && node --test test/

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, statSync, mkdirSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const scenarioBin = process.env.SCENARIO_BIN || join(root, 'target', 'release', 'scenario');
const sweepBin = process.env.SWEEP_BIN || join(root, 'target', 'release', 'sweep');
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
const work = mkdtempSync(join(tmpdir(), 'quadsim-replay-'));

let browser;
before(async () => {
  browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    // No sandbox as root; no background traffic on a closed network; WebGL in software.
    args: [
      '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    ],
  });
});
after(async () => {
  await browser?.close();
});

/** Runs `scenario NAME --replay` into a fresh folder; returns the folder and the process. */
function replay(name, extra = []) {
  const out = mkdtempSync(join(work, `${name}-`));
  const p = spawnSync(scenarioBin, [name, '--replay', '--quiet', '--out', out, ...extra], { encoding: 'utf8' });
  assert.equal(p.status, 0, `scenario ${name} failed: ${p.stderr}`);
  return { out, html: join(out, `${name}.html`), csv: join(out, `${name}.csv`), stderr: p.stderr };
}

/** Rows of the CSV by model: arrays of objects of numbers. */
function readCsv(path) {
  const [head, ...lines] = readFileSync(path, 'utf8').trim().split('\n');
  const cols = head.split(',');
  const byModel = {};
  for (const line of lines) {
    const cells = line.split(',');
    const row = {};
    cols.forEach((c, i) => { row[c] = c === 'model' ? cells[i] : Number(cells[i]); });
    (byModel[row.model] ||= []).push(row);
  }
  return byModel;
}

/** q_earth_body [w, x, y, z] of Z-Y-X Euler angles (the CSV's phi, theta, psi). */
function quatOf(r) {
  const [cr, sr] = [Math.cos(r.phi / 2), Math.sin(r.phi / 2)];
  const [cp, sp] = [Math.cos(r.theta / 2), Math.sin(r.theta / 2)];
  const [cy, sy] = [Math.cos(r.psi / 2), Math.sin(r.psi / 2)];
  return [
    cy * cp * cr + sy * sp * sr,
    cy * cp * sr - sy * sp * cr,
    cy * sp * cr + sy * cp * sr,
    sy * cp * cr - cy * sp * sr,
  ];
}
/** Rotation angle between two unit quaternions [w, x, y, z], rad: of a⁻¹ ⊗ b, by atan2 of its
 * vector and scalar parts (acos of the dot product would lose everything below ~1e-8 rad). */
function angleBetween(a, b) {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  const w = aw * bw + ax * bx + ay * by + az * bz;
  const x = aw * bx - ax * bw - ay * bz + az * by;
  const y = aw * by + ax * bz - ay * bw - az * bx;
  const z = aw * bz - ax * by + ay * bx - az * bw;
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}
/** Largest component difference of two quaternions, either sign (q and -q are one attitude). */
function quatDiff(a, b) {
  const d = (s) => Math.max(...a.map((v, i) => Math.abs(v - s * b[i])));
  return Math.min(d(1), d(-1));
}

/** Opens the page from file://, recording console errors and any request that leaves it. */
async function open(html) {
  const page = await browser.newPage({ viewport: { width: 1200, height: 800 } });
  const errors = [];
  const requests = [];
  const self = pathToFileURL(html).href;
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (r.url() !== self && !r.url().startsWith('data:')) requests.push(r.url()); });
  await page.goto(self);
  await page.waitForFunction(() => window.quadsimReplay && window.quadsimReplay.ready === true, null, { timeout: 20000 });
  return { page, errors, requests };
}

/** Pixel statistics of the drawn canvas: the variance of the luminance, and the share of a
 * centre box (a fifth of each side) and of the corners that differ from the background. */
async function pixels(page) {
  return page.evaluate(() => {
    const gl = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    const { data, width, height } = ctx.getImageData(0, 0, c.width, c.height);
    const bg = [0xdf, 0xe7, 0xee];
    let sum = 0; let sum2 = 0;
    for (let i = 0; i < data.length; i += 4) {
      const y = 0.299 * data[i] + 0.587 * data[i + 1] + 0.114 * data[i + 2];
      sum += y; sum2 += y * y;
    }
    const n = data.length / 4;
    const off = (x0, y0, w, h) => {
      let k = 0; let tot = 0;
      for (let y = y0; y < y0 + h; y++) for (let x = x0; x < x0 + w; x++) {
        const i = 4 * (y * width + x);
        const d = Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]);
        if (d > 30) k++;
        tot++;
      }
      return k / tot;
    };
    const bw = Math.floor(width / 5); const bh = Math.floor(height / 5);
    return {
      variance: sum2 / n - (sum / n) ** 2,
      centre: off(Math.floor((width - bw) / 2), Math.floor((height - bh) / 2), bw, bh),
      corner: off(0, height - bh, bw, bh),
    };
  });
}

/** Checks `pose` against the CSV at stored frames (exact) and between them (interpolation). */
async function checkPoses(page, csv, models) {
  for (const model of models) {
    const rows = csv[model];
    const frames = await page.evaluate((m) => window.quadsimReplay.frameTimes(m), model);
    const rowAt = new Map(rows.map((r, i) => [r.t, i]));
    // Stored frames: a quarter apart through the run, and the last. Equal to the CSV to 1e-9.
    const picks = [0, 1, Math.floor(frames.length / 4), Math.floor(frames.length / 2), frames.length - 1];
    for (const k of picks) {
      const t = frames[k];
      const r = rows[rowAt.get(t)];
      assert.ok(r, `${model}: frame time ${t} is a CSV sample time`);
      const pose = await page.evaluate(([m, tt]) => { window.quadsimReplay.seek(tt); return window.quadsimReplay.pose(m); }, [model, t]);
      const dp = Math.max(...pose.position.map((v, i) => Math.abs(v - [r.x, r.y, r.z][i])));
      const dq = quatDiff(pose.quaternion, quatOf(r));
      assert.ok(dp < 1e-9 && dq < 1e-9, `${model} at stored t = ${t}: position off by ${dp} m, quaternion by ${dq}`);
    }
    // Between frames: the CSV samples that are not frames. Linear interpolation over a frame
    // interval h has error at most h²/8 max|f''| (f'' from the CSV's second differences
    // around it; the bound is doubled for the finite-difference estimate), for the position
    // and, to first order, for slerp on the attitude (2|q''| is the angular acceleration).
    let checked = 0;
    for (let k = 0; k + 1 < frames.length && checked < 40; k += Math.max(1, Math.floor(frames.length / 40))) {
      const [ta, tb] = [frames[k], frames[k + 1]];
      const ia = rowAt.get(ta); const ib = rowAt.get(tb);
      if (ib - ia < 2 || ia < 1 || ib + 1 >= rows.length) continue;
      const h = tb - ta;
      let acc = 0; let qacc = 0;
      for (let i = ia; i <= ib; i++) {
        const dt1 = rows[i].t - rows[i - 1].t; const dt2 = rows[i + 1].t - rows[i].t;
        const dt = (dt1 + dt2) / 2;
        for (const c of ['x', 'y', 'z']) acc = Math.max(acc, Math.abs(rows[i + 1][c] - 2 * rows[i][c] + rows[i - 1][c]) / (dt * dt));
        const [q0, q1, q2] = [quatOf(rows[i - 1]), quatOf(rows[i]), quatOf(rows[i + 1])];
        const s1 = Math.sign(q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3]) || 1;
        const s2 = Math.sign(q2[0] * q1[0] + q2[1] * q1[1] + q2[2] * q1[2] + q2[3] * q1[3]) || 1;
        const dd = Math.hypot(...q1.map((v, j) => s2 * q2[j] - 2 * v + s1 * q0[j]));
        qacc = Math.max(qacc, 2 * dd / (dt * dt));
      }
      for (let i = ia + 1; i < ib; i++) {
        const r = rows[i];
        const pose = await page.evaluate(([m, tt]) => { window.quadsimReplay.seek(tt); return window.quadsimReplay.pose(m); }, [model, r.t]);
        const dp = Math.max(...pose.position.map((v, j) => Math.abs(v - [r.x, r.y, r.z][j])));
        const da = angleBetween(pose.quaternion, quatOf(r));
        const bound = 2 * (h * h / 8) * acc + 1e-12;
        const qbound = 2 * (h * h / 8) * qacc + 1e-9;
        assert.ok(dp <= bound, `${model} at t = ${r.t} between frames: position off by ${dp} m, bound ${bound}`);
        assert.ok(da <= qbound, `${model} at t = ${r.t} between frames: attitude off by ${da} rad, bound ${qbound}`);
        checked++;
      }
    }
    assert.ok(checked > 0, `${model}: no sample between frames was checked`);
  }
}

test('attitude_impulse: four models replay from file:// with no errors, no requests, and the CSV poses', async () => {
  const r = replay('attitude_impulse');
  const size = statSync(r.html).size;
  console.log(`attitude_impulse.html: ${size} bytes`);
  assert.ok(size < 2e6, `page of ${size} bytes`);
  const { page, errors, requests } = await open(r.html);
  const models = await page.evaluate(() => window.quadsimReplay.models);
  assert.deepEqual(models, ['rapier', 'full', 'nonlinear', 'linear']);
  const duration = await page.evaluate(() => window.quadsimReplay.duration);
  assert.ok(Math.abs(duration - 20) < 1e-9, `duration ${duration}`);
  await checkPoses(page, readCsv(r.csv), models);
  // At t = 0 the first vehicle is in the middle of the frame; the sky is in the corner.
  await page.evaluate(() => window.quadsimReplay.seek(0));
  const px = await pixels(page);
  console.log(`attitude_impulse pixels: ${JSON.stringify(px)}`);
  assert.ok(px.variance > 20, `a blank picture: variance ${px.variance}`);
  assert.ok(px.centre > 0.05, `no vehicle in the centre: ${px.centre}`);
  assert.ok(px.corner < 0.05, `the corner is not background: ${px.corner}`);
  // The picture for the README.
  await page.evaluate(() => window.quadsimReplay.seek(12));
  const shots = join(root, 'target', 'replay-screenshots');
  mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: join(shots, 'attitude_impulse.png') });
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});

test('figure8_fast: the page draws the reference dashed, from its first waypoint to its last, and the flight on it', async () => {
  const r = replay('figure8_fast', ['--models', 'full']);
  const { page, errors, requests } = await open(r.html);
  const refs = await page.evaluate(() => window.quadsimReplay.references);
  assert.equal(refs.length, 1, 'one reference');
  const pts = refs[0].points;
  // The trajectory from t = 1 s to 13.588 s every 20 ms, and its end: 631 points or 630 when
  // the span is a whole number of steps.
  const n = pts.length / 3;
  assert.ok(n >= 630 && n <= 632, `${n} points`);
  // It starts and ends at rest on the first and last waypoint, (0, 0, 1), exactly (the
  // minimum-snap polynomial passes through them to rounding).
  for (const p of [pts.slice(0, 3), pts.slice(-3)]) {
    assert.ok(Math.hypot(p[0], p[1], p[2] - 1) < 1e-9, `end point ${p}`);
  }
  // Its widest points are the figure's ends at x = ±2 m.
  const xs = pts.filter((_, i) => i % 3 === 0);
  assert.ok(Math.abs(Math.max(...xs) - 2) < 0.05 && Math.abs(Math.min(...xs) + 2) < 0.05, `x from ${Math.min(...xs)} to ${Math.max(...xs)}`);
  // The vehicle flies on it: at every 50th frame, within 4 cm of the nearest reference point
  // (the points are at most 6 cm apart at 3 m/s, so 3 cm from the course at worst, and the
  // tracking error is 0.2 cm RMS).
  const frames = await page.evaluate(() => window.quadsimReplay.frameTimes('full'));
  for (const t of frames.filter((_, i) => i % 50 === 0)) {
    const pose = await page.evaluate((tt) => { window.quadsimReplay.seek(tt); return window.quadsimReplay.pose('full'); }, t);
    let best = Infinity;
    for (let i = 0; i < pts.length; i += 3) {
      best = Math.min(best, Math.hypot(pose.position[0] - pts[i], pose.position[1] - pts[i + 1], pose.position[2] - pts[i + 2]));
    }
    assert.ok(best < 0.04, `at t = ${t}: ${best} m from the reference`);
  }
  // A run without a moving reference draws none.
  const hover = replay('hover', ['--models', 'full']);
  const h = await open(hover.html);
  assert.equal((await h.page.evaluate(() => window.quadsimReplay.references)).length, 0);
  await h.page.close();
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});

test('drop: the ground scenario replays, with the ground, a touch-down and the CSV poses', async () => {
  const r = replay('drop');
  const { page, errors, requests } = await open(r.html);
  const csv = readCsv(r.csv);
  // full, nonlinear and linear stop at the ground they do not have; rapier lands.
  await checkPoses(page, csv, ['rapier', 'full']);
  const last = csv.rapier[csv.rapier.length - 1];
  await page.evaluate((t) => window.quadsimReplay.seek(t), last.t);
  const pose = await page.evaluate(() => window.quadsimReplay.pose('rapier'));
  assert.ok(Math.abs(pose.position[2] - last.z) < 1e-9, 'rapier rests where the CSV says');
  const px = await pixels(page);
  assert.ok(px.variance > 20, `a blank picture: variance ${px.variance}`);
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});

test('an airframe with no collision shape still replays its rotors, and the command says so', async () => {
  const urdf = readFileSync(join(root, 'models', 'quadrotor.urdf'), 'utf8').replace(/<collision[\s\S]*?<\/collision>/g, '');
  assert.ok(!urdf.includes('<collision'));
  const path = join(work, 'no_collision.urdf');
  writeFileSync(path, urdf);
  const r = replay('hover', ['--airframe', path, '--duration', '2']);
  assert.match(r.stderr, /rotors only.*no collision shape/);
  const { page, errors } = await open(r.html);
  assert.equal(await page.evaluate(() => window.quadsimReplay.shapeCount()), 0);
  assert.equal(await page.evaluate(() => window.quadsimReplay.rotorCount()), 4);
  await page.evaluate(() => window.quadsimReplay.seek(0));
  const px = await pixels(page);
  assert.ok(px.centre > 0.02, `no rotors drawn in the centre: ${px.centre}`);
  assert.deepEqual(errors, [], 'console errors');
  await page.close();
});

test('takeoff_hover_land: the page stays small', async () => {
  const r = replay('takeoff_hover_land');
  const size = statSync(r.html).size;
  console.log(`takeoff_hover_land.html: ${size} bytes`);
  assert.ok(size < 2e6, `page of ${size} bytes`);
  const { page, errors } = await open(r.html);
  assert.deepEqual(errors, [], 'console errors');
  await page.close();
});

test('sweep --replay overlays the first runs, failed runs in red, with no errors', async () => {
  // Mass scales in [2.5, 3]: hover is impossible beyond 2.718, so some of the 12 runs fail.
  const dir = mkdtempSync(join(work, 'sweep-'));
  const file = join(dir, 'heavy.toml');
  writeFileSync(file, 'scenario = "hover_step"\nruns = 12\nseed = 4\nmodels = ["full"]\n[[vary]]\nparameter = "airframe.mass_scale"\ndistribution = { uniform = { min = 2.5, max = 3.0 } }\n');
  const p = spawnSync(sweepBin, [file, '--replay', '--quiet', '--out', dir], { encoding: 'utf8' });
  assert.equal(p.status, 0, p.stderr);
  const [head, ...csv] = readFileSync(join(dir, 'heavy.runs.csv'), 'utf8').trim().split('\n');
  const at = head.split(',').indexOf('failed');
  const failedRuns = csv.filter((l) => l.split(',')[at] === '1').map((l) => Number(l.split(',')[0]));
  assert.ok(failedRuns.length > 0 && failedRuns.length < 12, `failed runs ${failedRuns}`);
  const { page, errors, requests } = await open(join(dir, 'heavy.html'));
  const models = await page.evaluate(() => window.quadsimReplay.models);
  assert.equal(models.length, 12);
  for (let i = 0; i < 12; i++) {
    assert.equal(models[i], failedRuns.includes(i) ? `run ${i} (failed)` : `run ${i}`);
  }
  // Every run starts at the scenario's start, 10 m up.
  await page.evaluate(() => window.quadsimReplay.seek(0));
  const pose = await page.evaluate((m) => window.quadsimReplay.pose(m), models[0]);
  assert.ok(Math.abs(pose.position[2] - 10) < 1e-9, `run 0 starts at ${pose.position}`);
  const px = await pixels(page);
  assert.ok(px.variance > 20, `a blank picture: variance ${px.variance}`);
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});

/** A world's CSV rows by `model vehicle`: objects of numbers (model and vehicle as text). */
function readWorldCsv(path) {
  const [head, ...lines] = readFileSync(path, 'utf8').trim().split('\n');
  const cols = head.split(',');
  const byTrack = {};
  for (const line of lines) {
    const cells = line.split(',');
    const row = {};
    cols.forEach((c, i) => { row[c] = c === 'model' || c === 'vehicle' ? cells[i] : Number(cells[i]); });
    (byTrack[`${row.model} ${row.vehicle}`] ||= []).push(row);
  }
  return byTrack;
}

/** At a dozen frames, every track's pose(model, vehicle) is the CSV's sample of that time:
 * the frames are samples, stored as float64, so to rounding of the quaternion's conversion.
 * One seek per time for all tracks (a seek renders the scene). */
async function checkWorldPoses(page, csv) {
  const tracks = Object.keys(csv);
  const times = await page.evaluate((n) => window.quadsimReplay.frameTimes(n), tracks[0]);
  const every = Math.max(1, Math.floor(times.length / 12));
  let checked = 0;
  for (const t of times.filter((_, k) => k % every === 0 || k === times.length - 1)) {
    const poses = await page.evaluate(([tt, names]) => {
      window.quadsimReplay.seek(tt);
      return names.map((n) => window.quadsimReplay.pose(...n.split(' ')));
    }, [t, tracks]);
    tracks.forEach((track, k) => {
      const r = csv[track].find((row) => row.t === t);
      assert.ok(r, `${track}: frame at ${t} s is not a CSV sample`);
      const pose = poses[k];
      const dp = Math.max(...pose.position.map((x, j) => Math.abs(x - [r.x, r.y, r.z][j])));
      assert.ok(dp < 1e-12, `${track} at ${t} s: position off by ${dp} m`);
      assert.ok(angleBetween(pose.quaternion, quatOf(r)) < 1e-7, `${track} at ${t} s: attitude`);
      checked++;
    });
  }
  return checked;
}

test('wall_strike: the world replays with its wall, the contact marker from its start, and the CSV poses', async () => {
  const r = replay('wall_strike');
  const { page, errors, requests } = await open(r.html);
  const api = (f, ...a) => page.evaluate(([name, args]) => window.quadsimReplay[name](...args), [f, a]);
  assert.deepEqual(await page.evaluate(() => window.quadsimReplay.models), ['rapier cf1', 'full cf1']);
  assert.deepEqual(await page.evaluate(() => window.quadsimReplay.vehicles), ['cf1']);
  assert.equal(await api('obstacleCount'), 1);
  const contacts = await api('contacts');
  const [row] = readFileSync(join(r.out, 'wall_strike.contacts.csv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split(','));
  assert.equal(contacts.length, 1);
  assert.deepEqual([contacts[0].model, contacts[0].vehicle, contacts[0].other], [row[0], row[2], row[3]]);
  assert.equal(contacts[0].t_s, Number(row[1]));
  // The marker shows from the contact's start on, not before.
  await api('seek', contacts[0].t_s - 0.01);
  assert.equal(await api('contactsShown'), 0);
  await api('seek', contacts[0].t_s);
  assert.equal(await api('contactsShown'), 1);
  const checked = await checkWorldPoses(page, readWorldCsv(r.csv));
  assert.ok(checked >= 2 * 12, `${checked} frames checked`);
  // Without a vehicle, a model's pose is its first vehicle's (the single-vehicle call).
  await api('seek', 0.05);
  assert.deepEqual(await api('pose', 'rapier'), await api('pose', 'rapier', 'cf1'));
  const px = await pixels(page);
  assert.ok(px.variance > 20, `a blank picture: variance ${px.variance}`);
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});

test('swarm_swap: every vehicle of every model replays where the CSV has it', async () => {
  const r = replay('swarm_swap');
  const { page, errors, requests } = await open(r.html);
  const models = await page.evaluate(() => window.quadsimReplay.models);
  assert.equal(models.length, 16);
  assert.deepEqual(await page.evaluate(() => window.quadsimReplay.vehicles), ['cf1', 'cf2', 'cf3', 'cf4', 'cf5', 'cf6', 'cf7', 'cf8']);
  const checked = await checkWorldPoses(page, readWorldCsv(r.csv));
  assert.ok(checked >= 16 * 12, `${checked} frames checked`);
  await page.evaluate(() => window.quadsimReplay.seek(5));
  const px = await pixels(page);
  assert.ok(px.variance > 20, `a blank picture: variance ${px.variance}`);
  const shots = join(root, 'target', 'replay-screenshots');
  mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: join(shots, 'swarm_swap.png') });
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});

// Keep a copy of the README's picture where the docs expect it when asked to.
after(() => {
  if (process.env.QUADSIM_UPDATE_DOCS) {
    copyFileSync(join(root, 'target', 'replay-screenshots', 'attitude_impulse.png'), join(root, 'docs', 'figures', 'replay_attitude_impulse.png'));
  }
});

test('flightlog predict --replay: the measured flight, and each model restarted from it at every start point', async () => {
  const flightlogBin = process.env.FLIGHTLOG_BIN || join(root, 'target', 'release', 'flightlog');
  const dir = mkdtempSync(join(work, 'flightlog-'));
  const log = join(dir, 'E8_log00.csv');
  let p = spawnSync(flightlogBin, ['import', join(root, 'data', 'crazypad', 'motor_data', 'E8_log00'), '--format', 'cfusd', '--out', log], { encoding: 'utf8' });
  assert.equal(p.status, 0, p.stderr);
  p = spawnSync(flightlogBin, ['predict', log, '--airframe', 'crazyflie', '--models', 'full,rapier', '--replay', '--quiet', '--out', dir], { encoding: 'utf8' });
  assert.equal(p.status, 0, p.stderr);
  // The log's rows: position, and the attitude from roll and yaw (its pitch is not logged:
  // 0, as the prediction fills it).
  const [head, ...lines] = readFileSync(log, 'utf8').trim().split('\n');
  const cols = head.split(',');
  const at = (c) => cols.indexOf(c);
  const rows = lines.map((l) => {
    const c = l.split(',').map(Number);
    return { t: c[at('t')], x: c[at('x')], y: c[at('y')], z: c[at('z')], phi: c[at('roll')], theta: 0, psi: c[at('yaw')] };
  });
  const rowAt = new Map(rows.map((r) => [r.t, r]));
  const html = join(dir, 'E8_log00.predict.html');
  assert.ok(statSync(html).size < 3e6, `page of ${statSync(html).size} bytes`);
  const { page, errors, requests } = await open(html);
  const models = await page.evaluate(() => window.quadsimReplay.models);
  assert.deepEqual(models, ['measured', 'full', 'rapier']);
  const poseAt = (m, t) => page.evaluate(([mm, tt]) => { window.quadsimReplay.seek(tt); return window.quadsimReplay.pose(mm); }, [m, t]);
  // The measured track is the log: at its frames, the rows' poses (float64 frames: to 1e-9).
  const measured = await page.evaluate(() => window.quadsimReplay.frameTimes('measured'));
  for (const t of measured.filter((_, k) => k % 200 === 0)) {
    const r = rowAt.get(t);
    assert.ok(r, `measured frame at ${t} s is not a log row`);
    const pose = await poseAt('measured', t);
    const dp = Math.max(...pose.position.map((v, i) => Math.abs(v - [r.x, r.y, r.z][i])));
    assert.ok(dp < 1e-9 && angleBetween(pose.quaternion, quatOf(r)) < 1e-7, `measured at ${t} s: ${dp} m`);
  }
  for (const model of ['full', 'rapier']) {
    // A model's frames at log-row times are its restarts (the frames between fall every
    // 1/60 s from a start, off the log's rows): there it is the measured state, exactly.
    const times = await page.evaluate((m) => window.quadsimReplay.frameTimes(m), model);
    const restarts = times.filter((t) => rowAt.has(t));
    assert.ok(restarts.length > 100, `${model}: ${restarts.length} restarts`);
    let drift = 0;
    for (const t of restarts.filter((_, k) => k % 10 === 0)) {
      const r = rowAt.get(t);
      const pose = await poseAt(model, t);
      const dp = Math.max(...pose.position.map((v, i) => Math.abs(v - [r.x, r.y, r.z][i])));
      assert.ok(dp < 1e-9 && angleBetween(pose.quaternion, quatOf(r)) < 1e-7, `${model} restart at ${t} s: ${dp} m`);
      // Its last frame before the restart is its own prediction, off the log by its error.
      const k = times.indexOf(t);
      if (k > 0 && !rowAt.has(times[k - 1])) {
        const before = await poseAt(model, times[k - 1]);
        const mp = await poseAt('measured', times[k - 1]);
        drift = Math.max(drift, Math.hypot(...before.position.map((v, i) => v - mp.position[i])));
      }
    }
    // Flown, not copied: 0.1 s open loop drifts by millimetres (docs/flightlog.md's table).
    assert.ok(drift > 1e-4, `${model}: drift ${drift} m`);
  }
  const px = await pixels(page);
  assert.ok(px.variance > 20, `a blank picture: variance ${px.variance}`);
  assert.deepEqual(errors, [], 'console errors');
  assert.deepEqual(requests, [], 'requests besides the page');
  await page.close();
});
