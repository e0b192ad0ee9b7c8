// Decodes an MCAP log of `laserslam record` with Foxglove's own libraries (@mcap/core for the
// container, CRCs checked; @foxglove/rosmsg + @foxglove/rosmsg2-serialization for the CDR
// messages, by the file's own schemas) and compares its /scan messages with a CARMEN log of the
// same device stream (ROBOTLASER1 lines: start angle, angular step, maximum range, readings with
// 0 for no echo, time stamp): the first scans of both are the same scans.
// Usage: node decode_record.mjs RECORD.mcap RECORD.clf
import { Checks, decodeMcap } from "./mcap_decoding.mjs";
import fs from "node:fs";

const [mcapPath, clfPath] = process.argv.slice(2);
const checks = new Checks();
const check = (ok, what) => checks.check(ok, what);

// ROBOTLASER1 type start_angle fov step max_range accuracy remission_mode N r1..rN
// M m1..mM laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv forward side
// turn_axis timestamp host logger_timestamp
function clfScans(path) {
  const scans = [];
  for (const line of fs.readFileSync(path, "utf8").split("\n")) {
    const f = line.trim().split(/\s+/);
    if (f[0] !== "ROBOTLASER1") continue;
    const count = Number(f[8]);
    const ranges = f.slice(9, 9 + count).map(Number);
    scans.push({
      angleMin: Number(f[2]),
      angleIncrement: Number(f[4]),
      rangeMax: Number(f[5]),
      ranges,
      timestamp: Number(f[f.length - 3]),
    });
  }
  return scans;
}

const messages = await decodeMcap(new Uint8Array(fs.readFileSync(mcapPath)), checks);
const scans = messages.get("/scan") ?? [];
const carmen = clfScans(clfPath);
check(carmen.length > 0, "scans in the CARMEN log");
check(scans.length >= carmen.length, `${scans.length} /scan messages, ${carmen.length} CARMEN scans`);
const close = (a, b, tolerance) => Math.abs(a - b) <= tolerance;
for (let i = 0; i < Math.min(carmen.length, scans.length); i++) {
  const m = scans[i];
  const c = carmen[i];
  const stamp = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9;
  check(close(stamp, c.timestamp, 1e-6), `scan ${i}: stamp ${stamp} vs ${c.timestamp}`);
  check(close(m.angle_min, c.angleMin, 1e-6), `scan ${i}: angle_min ${m.angle_min}`);
  check(close(m.angle_increment, c.angleIncrement, 1e-6), `scan ${i}: angle_increment`);
  check(close(m.range_max, c.rangeMax, 1e-5), `scan ${i}: range_max ${m.range_max}`);
  check(m.ranges.length === c.ranges.length, `scan ${i}: ${m.ranges.length} ranges`);
  for (let b = 0; b < c.ranges.length; b++) {
    const r = m.ranges[b];
    const echo = Number.isFinite(r) && r >= m.range_min && r <= m.range_max;
    if (c.ranges[b] === 0) {
      check(!echo, `scan ${i} beam ${b}: no echo in the CARMEN log, ${r} in the MCAP log`);
    } else {
      check(echo && close(r, c.ranges[b], 1e-5), `scan ${i} beam ${b}: ${r} vs ${c.ranges[b]}`);
    }
  }
}
console.log(`${scans.length} /scan messages decoded, the first ${carmen.length} as in the CARMEN log`);
checks.finish();
