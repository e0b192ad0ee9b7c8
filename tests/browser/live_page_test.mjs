// A live `--serve` run watched by chromium: the page's pose is updated at least 5 times a second
// while the job runs, and the map the page ends with is map.pgm, cell for cell. For slam (the
// graph method, the default) also what the page showed while the job ran, against the
// simulator's truth: the trajectory and the map on the true walls; and the page's trajectory at
// the end is trajectory.tum.
// Usage: node live_page_test.mjs --cli build/bin/laserslam --work DIR [--command headslam]
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { join, resolve } from 'node:path';
import { argument, check, fail, launch, openPage, readMapYaml, readPgm, run } from './browser.mjs';

const cli = argument('cli');
const work = resolve(argument('work', 'browser-live-work'));
const command = argument('command', 'headslam');
const browser = await launch();
mkdirSync(work, { recursive: true });

const sim = join(work, 'sim');
const out = join(work, command);
let args;
if (command === 'navigate') {
  args = ['navigate', '--scenario', 'wheelchair-outdoor', '--seed', '3', '--out', out];
} else if (command === 'slam') {
  // The default method (graph) on the wheelchair's 150 m block loop with wheel odometry, which
  // it closes: scans at 2 Hz (379) and no refinement keep it to about 3 s of CPU. (The particle
  // filter's page is RbpfLivePublisher's, which headslam's run tests; `slam` on the helmet walks
  // without odometry or IMU is metres off truth, with either method.)
  await run(cli, ['sim', '--scenario', 'wheelchair-outdoor', '--out', sim, '--seed', '1', '--set', 'laser.scan_rate_hz=2']);
  args = ['slam', '--log', join(sim, 'laser.log'), '--out', out, '--set', 'refinement.enabled=false'];
} else {
  await run(cli, ['sim', '--scenario', 'corridor-open', '--out', sim, '--seed', '1']);
  args = ['headslam', '--log', join(sim, 'laser.log'), '--imu', join(sim, 'imu.log'), '--out', out];
}
// The page can update the pose only as often as the estimator moves it: an RBPF moves at its
// updates (every 0.5 m or so), each costing the particles' scan matching, and on a loaded machine
// 30 particles give fewer than 5 updates a second. Few particles keep the estimator fast, so that
// what is measured is the serving path, not the filter's speed; 20 updates a second at most
// (the default is 10) keeps bursts of poses from falling under 5 a second by jitter alone.
if (command === 'headslam') args.push('--particles', argument('particles', '4'));
// slam's frames are large (see the rate below): 5 a second keep the server's PNG encoding, which
// is most of the test's CPU, down.
const serveRate = command === 'slam' ? '5' : '20';
const job = spawn(cli, [...args, '--quiet', '--serve', '0', '--serve-wait', '--serve-rate', serveRate], { stdio: ['ignore', 'pipe', 'pipe'] });
let stderr = '';
const url = await new Promise((resolveUrl, reject) => {
  job.stderr.on('data', (chunk) => {
    stderr += chunk;
    const match = /live page on (http:\/\/[^\s]+)/.exec(stderr);
    if (match) resolveUrl(match[1]);
  });
  job.on('close', (code) => reject(new Error(command + ' exited ' + code + ' before serving: ' + stderr)));
});
const exited = new Promise((resolveExit) => job.on('close', resolveExit));
const { page, errors } = await openPage(browser, { width: 1200, height: 900 });
await page.goto(url);
await page.waitForFunction(() => window.laserslamReport.live && window.laserslamReport.live.done, null, { timeout: 300000 });
const code = await exited;
check(code === 0, command + ' --serve exited ' + code);
check(errors.length === 0, 'live page without console errors ' + JSON.stringify(errors));

// Pose updates per second over the run, from the page's own clock.
const times = await page.evaluate(() => window.laserslamReport.live.poseTimes);
const seconds = (times[times.length - 1] - times[0]) / 1000;
const rate = (times.length - 1) / Math.max(seconds, 1e-9);
console.log(`pose updates: ${times.length} in ${seconds.toFixed(2)} s = ${rate.toFixed(1)} per second`);
// slam's outdoor map is 80 × 65 m seen by an 18 m laser: each frame carries about a hundred
// changed 64-cell tiles, which the server encodes as PNG, and a rebuild all 300. On this loaded
// 2-core machine that gave 2 to 3 frames a second (load average 12 to 14): there the page must
// still follow the run, at least once a second.
const minRate = command === 'slam' ? 1 : 5;
check(times.length > 10 && rate >= minRate, `the page updates the pose at least ${minRate} times per second`);

if (!existsSync(join(out, 'map.pgm'))) {
  // navigate writes no map.pgm: its page must end at the final pose and have shown the plan.
  const last = readFileSync(join(out, 'trajectory.tum'), 'utf8').trim().split('\n').pop().split(/\s+/).map(Number);
  const shown = await page.evaluate(() => ({ pose: window.laserslamReport.live.lastPose, plan: window.laserslamReport.live.maxPlanPoints, landmarks: window.laserslamReport.live.maxLandmarks }));
  check(Math.hypot(shown.pose[0] - last[1], shown.pose[1] - last[2]) < 1e-3, `the page ends at the final pose (${shown.pose} vs ${last.slice(1, 3)})`);
  check(shown.plan > 1 && shown.landmarks > 0, `the page showed the plan (${shown.plan} points) and landmarks (${shown.landmarks})`);
  await browser.close();
  process.exit();
}
const pgm = readPgm(join(out, 'map.pgm'));
const yaml = readMapYaml(join(out, 'map.yaml'));
if (command === 'slam') await checkWhileRunning(page, sim, out, pgm, yaml);
const x0 = Math.round(yaml.originX / yaml.resolution);
const y0 = Math.round(yaml.originY / yaml.resolution);
const cells = classes(await page.evaluate(([x, y, w, h]) => window.laserslamReport.live.exportCells(x, y, w, h), [x0, y0, pgm.width, pgm.height]));
let differ = 0;
let occupied = 0;
for (let i = 0; i < cells.length; i += 1) {
  const expected = pgm.pixels[i] === 0 ? 2 : pgm.pixels[i] === 254 ? 1 : 0;
  const shown = cells[i] === 3 ? 0 : cells[i];
  if (expected === 2) occupied += 1;
  if (shown !== expected) {
    differ += 1;
    if (differ <= 5) console.log(`differs at pixel (${i % pgm.width}, ${Math.floor(i / pgm.width)}): map.pgm ${pgm.pixels[i]}, page class ${cells[i]}`);
  }
}
check(occupied > 100 && differ === 0, `the page's final map equals map.pgm (${pgm.width}×${pgm.height}, ${occupied} occupied, ${differ} cells differ)`);
if (differ && process.exitCode === undefined) fail('maps differ');
await browser.close();

// The page's occupancy classes (exportCells: one digit per cell) as numbers.
function classes(digits) {
  return Uint8Array.from(digits, (c) => c.charCodeAt(0) - 48);
}

// The TUM file's poses as [t, x, y].
function tum(path) {
  return readFileSync(path, 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#')).map((l) => l.trim().split(/\s+/).map(Number).slice(0, 3));
}

// The rotation and translation that put `from` onto `to` (2D, least squares, Horn's closed form).
function fit(from, to) {
  const n = from.length;
  const mean = (v, k) => v.reduce((s, p) => s + p[k], 0) / n;
  const [fx, fy, tx, ty] = [mean(from, 0), mean(from, 1), mean(to, 0), mean(to, 1)];
  let sxx = 0; let sxy = 0; let syx = 0; let syy = 0;
  for (let i = 0; i < n; i += 1) {
    const [ax, ay, bx, by] = [from[i][0] - fx, from[i][1] - fy, to[i][0] - tx, to[i][1] - ty];
    sxx += ax * bx; sxy += ax * by; syx += ay * bx; syy += ay * by;
  }
  const angle = Math.atan2(sxy - syx, sxx + syy);
  const [c, s] = [Math.cos(angle), Math.sin(angle)];
  return (p) => [c * (p[0] - fx) - s * (p[1] - fy) + tx, s * (p[0] - fx) + c * (p[1] - fy) + ty];
}

// The graph method's page while the job ran (the frames before its result), against the
// simulator: the true path (truth.tum, one pose per scan) and the true walls (world_map.pgm).
async function checkWhileRunning(page, sim, out, pgm, yaml) {
  const truth = tum(join(sim, 'truth.tum'));
  const final = tum(join(out, 'trajectory.tum'));
  const shown = await page.evaluate(() => { const l = window.laserslamReport.live; return { before: l.beforeFinal.trajectory, resets: l.beforeFinal.trajectoryResets, closuresBefore: l.beforeFinal.loopClosures, closures: l.loopClosures, end: { t: l.trajectory.t, x: l.trajectory.x, y: l.trajectory.y } }; });
  const metrics = JSON.parse(readFileSync(join(out, 'metrics.json'), 'utf8'));
  // The loop closures, all of them at the end (the loop closes in the last nodes, whose search
  // and solution come with the job's end: few or none are shown while it runs).
  check(shown.closures > 0 && shown.closures === metrics.loop_closures, `the page shows all ${metrics.loop_closures} loop closures at the end (${shown.closures}; ${shown.closuresBefore} while running)`);
  // The back end's solutions moved the past while the page watched: it redrew the trajectory.
  // (How often depends on the machine's speed: rebuilds are at most one a second of wall time.)
  check(shown.resets >= 1, `the page redrew the trajectory from the solved graph while running (${shown.resets} times)`);
  // At the end the page draws the job's trajectory, trajectory.tum (to the page's 0.1 mm).
  const endError = Math.max(...final.map((p, i) => Math.hypot(shown.end.x[i] - p[1], shown.end.y[i] - p[2])));
  check(shown.end.x.length === final.length && endError <= 2e-4, `the page's trajectory at the end is trajectory.tum (${shown.end.x.length} of ${final.length} poses, ${endError.toFixed(5)} m apart at most)`);
  // While running it drew every scan up to its last frame, each where the graph had it then:
  // within 10 cm (two cells) of the true path after the best rigid alignment. Before the loop
  // closes, the front end's drift over the 150 m loop (odometry 0.5 % scale, 1 cm/√m) is what
  // separates the live path from truth; a page drawing the nodes' first poses, or a frame
  // behind, is off by the drift the closures remove or by a scan's 0.4 m.
  const before = shown.before;
  const byTime = new Map(truth.map((p) => [p[0].toFixed(3), p]));
  const pairs = before.t.map((t, i) => [[before.x[i], before.y[i]], byTime.get(t.toFixed(3))]).filter((p) => p[1]);
  // The scans after the last frame the server took go out with the result; how many depends on
  // the machine's speed (on a quiet one the last 14 % of this short log), so at least half.
  check(before.t.length >= 0.5 * truth.length && pairs.length === before.t.length, `the page drew ${before.t.length} of ${truth.length} scans' poses while the job ran, each at a true scan time`);
  const toTruth = fit(pairs.map((p) => p[0]), pairs.map((p) => [p[1][1], p[1][2]]));
  const rms = Math.sqrt(pairs.reduce((s, [e, t]) => { const q = toTruth(e); return s + (q[0] - t[1]) ** 2 + (q[1] - t[2]) ** 2; }, 0) / pairs.length);
  check(rms <= 0.1, `the page's trajectory while running is within two cells of the true path (RMS ${rms.toFixed(4)} m after alignment)`);
  // The map it showed then: its walls are the world's. Each occupied cell, moved into the world
  // by the final trajectory's alignment to truth, lies within two cells (10 cm: a cell each way
  // for the map's and the world's quantisation) of a true wall.
  const world = readPgm(join(sim, 'world_map.pgm'));
  const worldYaml = readMapYaml(join(sim, 'world_map.yaml'));
  const mapToWorld = fit(final.map((p) => [p[1], p[2]]), truth.map((p) => [p[1], p[2]]));
  const wallNear = (w) => {
    const col = Math.floor((w[0] - worldYaml.originX) / worldYaml.resolution);
    const row = world.height - 1 - Math.floor((w[1] - worldYaml.originY) / worldYaml.resolution);
    for (let dr = -2; dr <= 2; dr += 1) for (let dc = -2; dc <= 2; dc += 1) {
      const [r, c] = [row + dr, col + dc];
      if (r >= 0 && c >= 0 && r < world.height && c < world.width && world.pixels[r * world.width + c] === 0) return true;
    }
    return false;
  };
  const margin = 40;
  const [x0, y0] = [Math.round(yaml.originX / yaml.resolution) - margin, Math.round(yaml.originY / yaml.resolution) - margin];
  const [w, h] = [pgm.width + 2 * margin, pgm.height + 2 * margin];
  const cells = classes(await page.evaluate(([x, y, cw, ch]) => window.laserslamReport.live.exportCells(x, y, cw, ch, true), [x0, y0, w, h]));
  let occupied = 0; let onWalls = 0; let known = 0;
  for (let i = 0; i < cells.length; i += 1) {
    if (cells[i] !== 0) known += 1;
    if (cells[i] !== 2) continue;
    occupied += 1;
    const center = [(x0 + (i % w) + 0.5) * yaml.resolution, (y0 + h - 1 - Math.floor(i / w) + 0.5) * yaml.resolution];
    if (wallNear(mapToWorld(center))) onWalls += 1;
  }
  check(occupied > 100 && onWalls === occupied, `the map the page showed while running lies on the true walls (${onWalls} of ${occupied} occupied cells within 10 cm of one, ${known} cells known)`);
}
