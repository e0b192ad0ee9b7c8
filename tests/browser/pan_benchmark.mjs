// Frame times of the report's map canvas while panning a large map (a benchmark: it measures and
// prints, it asserts nothing). Make the page with bench/report_fixture_runner first:
//   build/release/bench/report_fixture_runner --out /tmp/pan   (10,000 × 10,000 cells)
//   node tests/browser/pan_benchmark.mjs --page /tmp/pan/report.html [--frames 240]
// For each zoom (whole map, 1 cell per pixel, 4 pixels per cell) it pans `frames` frames by
// requestAnimationFrame and reports the frame intervals and the time the draw took in them.
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { argument, launch, openPage } from './browser.mjs';

const page_path = resolve(argument('page'));
const frames = Number(argument('frames', '240'));
const browser = await launch();
const { page, errors } = await openPage(browser, { width: 1280, height: 960 });
const loadStart = Date.now();
await page.goto(pathToFileURL(page_path).href, { timeout: 600000 });
await page.evaluate(() => window.laserslamReport.ready);
const loadSeconds = (Date.now() - loadStart) / 1000;
const stats = (values) => {
  const sorted = values.slice().sort((a, b) => a - b);
  const at = (q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return { median: at(0.5), p95: at(0.95), max: sorted[sorted.length - 1] };
};
const results = { page: page_path, load_s: loadSeconds, errors };
for (const [name, setup] of [
  ['whole map', 'view.fit()'],
  ['1 cell per pixel', 'view.scale = 1 / view.maps[0].meta.resolution_m'],
  ['4 pixels per cell', 'view.scale = 4 / view.maps[0].meta.resolution_m'],
]) {
  const run = await page.evaluate(async ([code, count]) => {
    const view = window.laserslamReport.panels[0].view;
    // eslint-disable-next-line no-new-func
    new Function('view', code)(view);
    view.draw();
    const plain = await view.benchmarkPan(count, 6);
    // Again, reading a pixel back after each draw: that waits for the rasterization, so the
    // draw time then includes the pixels, not only the commands.
    const draw = view.draw.bind(view);
    view.draw = () => {
      const start = performance.now();
      draw();
      view.mapCanvas.getContext('2d').getImageData(0, 0, 1, 1);
      view.overlayCanvas.getContext('2d').getImageData(0, 0, 1, 1);
      view.lastDrawMs = performance.now() - start;
    };
    const flushed = await view.benchmarkPan(count, 6);
    view.draw = draw;
    return { intervals: plain.intervals, draws: plain.draws, rastered: flushed.draws, rastered_intervals: flushed.intervals };
  }, [setup, frames]);
  const intervals = stats(run.intervals);
  const draws = stats(run.draws);
  results[name] = {
    fps_median: 1000 / intervals.median,
    interval_ms: intervals,
    draw_ms: draws,
    draw_and_raster_ms: stats(run.rastered),
    interval_with_raster_ms: stats(run.rastered_intervals),
    frames_over_16_7_ms: run.intervals.filter((v) => v > 1000 / 60 + 1).length,
  };
}
console.log(JSON.stringify(results, null, 2));
await browser.close();
