// Decodes a laserslam run.mcap with Foxglove's own libraries (@mcap/core for the container, CRCs
// checked; @foxglove/rosmsg + @foxglove/rosmsg2-serialization for the CDR messages, by the
// file's own schemas), as Foxglove does when the file is opened. Checks that every message
// decodes with no byte left over, that the summary's index reads the same messages, and that the
// /map grid has the size of map.pgm.
// Usage: node decode_run.mjs RUN.mcap MAP.pgm
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";
import fs from "node:fs";

const [mcapPath, pgmPath] = process.argv.slice(2);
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
    console.error(`FAIL: ${what}`);
  }
}

function pgmSize(path) {
  const header = fs.readFileSync(path).subarray(0, 64).toString("latin1");
  const [magic, width, height] = header.split(/\s+/);
  return { magic, width: Number(width), height: Number(height) };
}

const bytes = new Uint8Array(fs.readFileSync(mcapPath));
const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers });
stream.append(bytes);
const schemas = new Map();
const readers = new Map();
const counts = new Map();
let maps = [];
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
    counts.set(topic, (counts.get(topic) ?? 0) + 1);
    if (topic === "/map") maps.push(message);
  }
}
check(stream.done(), "the stream reader reached the footer");

// The same messages through the summary's chunk indexes.
const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  },
  decompressHandlers,
});
let indexedCount = 0;
for await (const message of indexed.readMessages({ validateCrcs: true })) indexedCount++;
const total = [...counts.values()].reduce((a, b) => a + b, 0);
check(indexedCount === total, `indexed reading gives ${indexedCount} messages, streamed ${total}`);
check(indexed.statistics?.messageCount === BigInt(total), "statistics count every message");

const pgm = pgmSize(pgmPath);
check(maps.length >= 1, "a /map message");
const map = maps[maps.length - 1];
if (map) {
  check(map.info.width === pgm.width && map.info.height === pgm.height,
        `/map ${map.info.width}x${map.info.height}, map.pgm ${pgm.width}x${pgm.height}`);
  check(map.data.length === pgm.width * pgm.height, "/map holds a value per cell");
}
for (const topic of ["/scan", "/tf", "/trajectory", "/odom"]) {
  check((counts.get(topic) ?? 0) > 0, `messages on ${topic}`);
}
for (const [topic, count] of counts) console.log(`${topic}: ${count} messages decoded`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
