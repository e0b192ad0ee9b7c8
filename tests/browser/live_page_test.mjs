// A live `--serve` run watched by chromium: the page's pose is updated at least 5 times a second
// while the job runs, and the map the page ends with is map.pgm, cell for cell.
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
} else {
  await run(cli, ['sim', '--scenario', 'corridor-open', '--out', sim, '--seed', '1']);
  args = command === 'slam'
    // A walk: no wheels. The particle filter publishes after every scan; the graph method
    // (the default) shows its map at the end only.
    ? ['slam', '--log', join(sim, 'laser.log'), '--out', out, '--no-odometry', '--method', 'filter']
    : ['headslam', '--log', join(sim, 'laser.log'), '--imu', join(sim, 'imu.log'), '--out', out];
}
// The page can update the pose only as often as the estimator moves it: an RBPF moves at its
// updates (every 0.5 m or so), each costing the particles' scan matching, and on a loaded machine
// 30 particles give fewer than 5 updates a second. Few particles keep the estimator fast, so that
// what is measured is the serving path, not the filter's speed; 20 updates a second at most
// (the default is 10) keeps bursts of poses from falling under 5 a second by jitter alone.
// slam without odometry runs the corridor walk in under a second with 4 particles (10 pose
// updates: too few to measure a rate); 12 keep it running for more than ten.
const particles = command === 'slam' ? '12' : '4';
if (command !== 'navigate') args.push('--particles', argument('particles', particles));
const job = spawn(cli, [...args, '--quiet', '--serve', '0', '--serve-wait', '--serve-rate', '20'], { stdio: ['ignore', 'pipe', 'pipe'] });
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
check(times.length > 10 && rate >= 5, 'the page updates the pose at least 5 times per second');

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
const x0 = Math.round(yaml.originX / yaml.resolution);
const y0 = Math.round(yaml.originY / yaml.resolution);
const cells = await page.evaluate(([x, y, w, h]) => window.laserslamReport.live.exportCells(x, y, w, h), [x0, y0, pgm.width, pgm.height]);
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
