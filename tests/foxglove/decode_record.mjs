// Decodes an MCAP log of `laserslam record` with Foxglove's own libraries (@mcap/core for the
// container, CRCs checked; @foxglove/rosmsg + @foxglove/rosmsg2-serialization for the CDR
// messages, by the file's own schemas) and compares its /scan messages with a CARMEN log of the
// same device stream (ROBOTLASER1 lines: start angle, angular step, maximum range, readings with
// 0 for no echo, time stamp): the first scans of both are the same scans.
// Usage: node decode_record.mjs RECORD.mcap RECORD.clf
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";
import fs from "node:fs";

const [mcapPath, clfPath] = process.argv.slice(2);
const decompressHandlers = {
  zstd: (buffer, size) => decompress(buffer, new Uint8Array(Number(size))),
};
let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) {
    passed++;
  } else {
    failed++;
    if (failed <= 20) console.error(`FAIL: ${what}`);
  }
}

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

const bytes = new Uint8Array(fs.readFileSync(mcapPath));
const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers });
stream.append(bytes);
const schemas = new Map();
const readers = new Map();
const scans = [];
let total = 0;
let record;
while ((record = stream.nextRecord())) {
  if (record.type === "Schema") schemas.set(record.id, record);
  if (record.type === "Channel") {
    const schema = schemas.get(record.schemaId);
    check(schema?.encoding === "ros2msg", `channel ${record.topic}: ros2msg schema`);
    check(record.messageEncoding === "cdr", `channel ${record.topic}: cdr messages`);
    const definition = parse(new TextDecoder().decode(schema.data), { ros2: true });
    readers.set(record.id, { topic: record.topic, reader: new MessageReader(definition) });
  }
  if (record.type === "Message") {
    const { topic, reader } = readers.get(record.channelId);
    let message;
    try {
      message = reader.readMessage(record.data);
    } catch (error) {
      check(false, `${topic} message ${record.sequence} decodes: ${error}`);
      continue;
    }
    check(!reader.lastReadHadTrailingBytes(), `${topic} message ${record.sequence}: no bytes left`);
    total++;
    if (topic === "/scan") scans.push(message);
  }
}
check(stream.done(), "the stream reader reached the footer (the file was closed)");

const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  },
  decompressHandlers,
});
let indexedCount = 0;
for await (const message of indexed.readMessages({ validateCrcs: true })) indexedCount++;
check(indexedCount === total, `indexed reading gives ${indexedCount} messages, streamed ${total}`);
check(indexed.statistics?.messageCount === BigInt(total), "statistics count every message");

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
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
