// The report of a CSAIL slam run, opened from file:// in chromium: loads without a console error,
// its map canvas shows map.pgm's occupied cells (read back from the pixels, within 1 %), the
// estimate has one vertex per pose of trajectory.tum, and toggling layers changes the pixels.
// Usage: node report_page_test.mjs --cli build/bin/laserslam --datasets ../shared/datasets --work DIR
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { gunzipSync } from 'node:zlib';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { argument, check, launch, openPage, readPgm, run, skip, tumPoses } from './browser.mjs';

const cli = argument('cli');
const datasets = argument('datasets', '../shared/datasets');
const work = resolve(argument('work', 'browser-test-work'));
const screenshot = argument('screenshot');
const scans = Number(argument('scans', '400'));
const log = join(datasets, 'csail', 'mit-csail.clf.gz');
if (!existsSync(log)) skip('no ' + log + ' (../shared/datasets is absent)');

const browser = await launch();
mkdirSync(work, { recursive: true });
// A short segment of the log keeps the test fast: its first `scans` laser scans.
const lines = gunzipSync(readFileSync(log)).toString('latin1').split('\n');
const segment = [];
let seen = 0;
for (const line of lines) {
  if (line.startsWith('FLASER') || line.startsWith('ROBOTLASER1')) seen += 1;
  if (seen > scans) break;
  segment.push(line);
}
const segmentLog = join(work, 'csail-segment.clf');
writeFileSync(segmentLog, segment.join('\n') + '\n');
const out = join(work, 'slam');
await run(cli, ['slam', '--log', segmentLog, '--out', out, '--quiet']);

const pgm = readPgm(join(out, 'map.pgm'));
let occupiedInPgm = 0;
for (const v of pgm.pixels) if (v === 0) occupiedInPgm += 1;
const viewport = { width: Math.max(1000, pgm.width + 60), height: Math.ceil((pgm.height + 60) / 0.68) + 260 };
const { page, errors } = await openPage(browser, viewport);
await page.goto(pathToFileURL(join(out, 'report.html')).href);
await page.evaluate(() => window.laserslamReport.ready);
const pageErrors = await page.evaluate(() => window.laserslamReport.errors);
check(errors.length === 0 && pageErrors.length === 0, 'report.html from file:// loads without console errors ' + JSON.stringify(errors.concat(pageErrors)));

// Occupied cells as the map canvas shows them, one cell per pixel.
const occupiedOnCanvas = await page.evaluate(() => {
  const view = window.laserslamReport.panels[0].view;
  const rect = view.fitOneToOne();
  const meta = view.maps[0].meta;
  const pixels = view.mapCanvas.getContext('2d').getImageData(rect.left, rect.top, rect.width, rect.height).data;
  let count = 0;
  for (let i = 0; i < pixels.length; i += 4) {
    if (pixels[i] === pixels[i + 2] && (254 - pixels[i]) / 254 > meta.occupied_probability) count += 1;
  }
  return count;
});
check(Math.abs(occupiedOnCanvas - occupiedInPgm) <= 0.01 * occupiedInPgm,
  `occupied cells on the canvas ${occupiedOnCanvas} vs map.pgm ${occupiedInPgm} (within 1 %)`);

const poses = tumPoses(join(out, 'trajectory.tum'));
const drawn = await page.evaluate(() => window.laserslamReport.panels[0].view.drawn.estimate);
check(drawn === poses && poses > 100, `estimate drawn with ${drawn} vertices, trajectory.tum has ${poses} poses`);

const hash = (canvasClass) => page.evaluate((name) => {
  const view = window.laserslamReport.panels[0].view;
  const canvas = name === 'map' ? view.mapCanvas : view.overlayCanvas;
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  let h = 0;
  let nonZero = 0;
  for (let i = 0; i < data.length; i += 1) { h = (h * 31 + data[i]) >>> 0; if (data[i]) nonZero += 1; }
  return { h, nonZero };
}, canvasClass);
const overlayBefore = await hash('overlay');
await page.click('label[data-layer="estimate"] input');
const overlayAfter = await hash('overlay');
check(overlayBefore.h !== overlayAfter.h && overlayAfter.nonZero < overlayBefore.nonZero, 'hiding the estimate changes the overlay pixels');
const mapBefore = await hash('map');
await page.click('label[data-layer="map"] input');
const mapAfter = await hash('map');
check(mapBefore.h !== mapAfter.h && mapAfter.nonZero === 0, 'hiding the map clears the map canvas');
await page.click('label[data-layer="map"] input');
await page.click('label[data-layer="estimate"] input');
check((await hash('overlay')).h === overlayBefore.h, 'showing the estimate again restores the overlay');

// The time line moves the cursor on the map.
const cursorDrawn = await page.evaluate(async () => {
  const panel = window.laserslamReport.panels[0];
  panel.setTime(panel.runs[0].trajectories[0].t[50]);
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  return panel.view.drawn['time cursor'];
});
check(cursorDrawn === 1, 'a time on the time line puts the cursor on the map');

// Loop closures as the back end hands them over (events of kind loop_closure, docs/report.md):
// two accepted, one down-weighted, added to this run's data. Each kind is its own layer, drawn
// with one line per closure, and ticks the time line in its colour.
const reportHtml = readFileSync(join(out, 'report.html'), 'utf8');
const dataOpen = '<script type="application/json" id="laserslam-data">';
const dataBegin = reportHtml.indexOf(dataOpen) + dataOpen.length;
const dataEnd = reportHtml.indexOf('</script>', dataBegin);
const data = JSON.parse(reportHtml.slice(dataBegin, dataEnd));
const estimate = data.runs[0].trajectories[0];
const closureAt = (i, j, accepted) => ({ kind: 'loop_closure', t: estimate.t[i], pose: [estimate.x[i], estimate.y[i], estimate.theta[i]],
  matched: [estimate.x[j], estimate.y[j], estimate.theta[j]], label: accepted ? 'accepted' : 'down-weighted', weight: accepted ? 1 : 0.05, accepted });
const n = estimate.t.length;
// The run's own closures (the graph method's), then three more of known kinds.
const own = data.runs[0].events.filter((e) => e.kind === 'loop_closure');
const ownAccepted = own.filter((e) => e.accepted).length;
const ownDownWeighted = own.length - ownAccepted;
data.runs[0].events.push(closureAt(n - 1, 5, true), closureAt(n - 20, 30, true), closureAt(Math.floor(n / 2), 10, false));
const withClosures = join(out, 'report-loop-closures.html');
writeFileSync(withClosures, reportHtml.slice(0, dataBegin) + JSON.stringify(data).replaceAll('<', '\\u003c') + reportHtml.slice(dataEnd));
const closurePage = await openPage(browser, viewport);
await closurePage.page.goto(pathToFileURL(withClosures).href);
await closurePage.page.evaluate(() => window.laserslamReport.ready);
const closuresDrawn = await closurePage.page.evaluate(() => {
  const { drawn } = window.laserslamReport.panels[0].view;
  return [drawn['loop closures'], drawn['loop closures (down-weighted)']];
});
check(closuresDrawn[0] === ownAccepted + 2 && closuresDrawn[1] === ownDownWeighted + 1,
  `loop closures drawn: ${closuresDrawn[0]} accepted (of ${ownAccepted} + 2), ${closuresDrawn[1]} down-weighted (of ${ownDownWeighted} + 1)`);
const timelineColours = await closurePage.page.evaluate(() => {
  const canvas = document.querySelector('.chart.timeline canvas');
  const pixels = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  // Exactly the closures' colours (#c00, #f08c00): the N_eff line is another red (#d01e1e).
  let red = 0;
  let orange = 0;
  for (let i = 0; i < pixels.length; i += 4) {
    if (pixels[i + 3] !== 255 || pixels[i + 2] !== 0) continue;
    if (pixels[i] === 204 && pixels[i + 1] === 0) red += 1;
    if (pixels[i] === 240 && pixels[i + 1] === 140) orange += 1;
  }
  return { red, orange, height: canvas.height };
});
// Each tick is 2 px wide over most of the chart's height (the N_eff line crosses some pixels).
const tickPixels = (count) => count * 2 * 0.5 * (timelineColours.height - 48);
check(timelineColours.red > tickPixels(2) && timelineColours.orange > tickPixels(1),
  `the time line ticks accepted (${timelineColours.red} red px) and down-weighted (${timelineColours.orange} orange px) closures`);
const closureOverlay = async () => closurePage.page.evaluate(() => {
  const canvas = window.laserslamReport.panels[0].view.overlayCanvas;
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  let h = 0;
  for (let i = 0; i < data.length; i += 1) h = (h * 31 + data[i]) >>> 0;
  return h;
});
const withDownWeighted = await closureOverlay();
await closurePage.page.click('label[data-layer="loop closures (down-weighted)"] input');
check((await closureOverlay()) !== withDownWeighted, 'hiding the down-weighted loop closures changes the overlay pixels');
check(closurePage.errors.length === 0, 'the page with loop closures loads without console errors ' + JSON.stringify(closurePage.errors));

if (screenshot) {
  await page.setViewportSize({ width: 1400, height: 1100 });
  await page.evaluate(() => window.laserslamReport.panels[0].view.fit());
  await page.evaluate(() => window.laserslamReport.panels[0].setTime(window.laserslamReport.panels[0].runs[0].trajectories[0].t[200]));
  await page.waitForTimeout(300);
  await page.screenshot({ path: screenshot, fullPage: false });
  console.log('screenshot: ' + screenshot);
}
await browser.close();
