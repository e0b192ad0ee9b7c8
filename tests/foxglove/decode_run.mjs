// Decodes a laserslam run.mcap with Foxglove's own libraries (@mcap/core for the container, CRCs
// checked; @foxglove/rosmsg + @foxglove/rosmsg2-serialization for the CDR messages, by the
// file's own schemas), as Foxglove does when the file is opened. Checks that every message
// decodes with no byte left over, that the summary's index reads the same messages, and that the
// /map grid has the size of map.pgm.
// Usage: node decode_run.mjs RUN.mcap MAP.pgm
import { Checks, decodeMcap } from "./mcap_decoding.mjs";
import fs from "node:fs";

const [mcapPath, pgmPath] = process.argv.slice(2);
const checks = new Checks();
const check = (ok, what) => checks.check(ok, what);

function pgmSize(path) {
  const header = fs.readFileSync(path).subarray(0, 64).toString("latin1");
  const [magic, width, height] = header.split(/\s+/);
  return { magic, width: Number(width), height: Number(height) };
}

const messages = await decodeMcap(new Uint8Array(fs.readFileSync(mcapPath)), checks);
const counts = new Map([...messages].map(([topic, list]) => [topic, list.length]));
const maps = messages.get("/map") ?? [];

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
checks.finish();
