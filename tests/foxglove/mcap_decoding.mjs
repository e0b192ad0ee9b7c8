// What decode_run.mjs and decode_record.mjs share: an MCAP file decoded as Foxglove decodes it
// (@mcap/core for the container, CRCs checked; @foxglove/rosmsg + @foxglove/rosmsg2-serialization
// for the CDR messages, by the file's own schemas), and a tally of the checks made on it.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";

const decompressHandlers = {
  zstd: (buffer, size) => decompress(buffer, new Uint8Array(Number(size))),
};

export class Checks {
  passed = 0;
  failed = 0;
  check(ok, what) {
    if (ok) {
      this.passed++;
    } else {
      this.failed++;
      if (this.failed <= 20) console.error(`FAIL: ${what}`);
    }
  }
  finish() {
    console.log(`${this.passed} passed, ${this.failed} failed`);
    process.exit(this.failed === 0 ? 0 : 1);
  }
}

// Every message of `bytes` streamed record by record and decoded: a Map topic → messages.
// Checks the schemas and encodings, that each message decodes with no byte left over, that the
// stream reaches the footer, and that the summary's chunk indexes and statistics give the same
// number of messages.
export async function decodeMcap(bytes, checks) {
  const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  stream.append(bytes);
  const schemas = new Map();
  const readers = new Map();
  const messages = new Map();
  let total = 0;
  let record;
  while ((record = stream.nextRecord())) {
    if (record.type === "Schema") schemas.set(record.id, record);
    if (record.type === "Channel") {
      const schema = schemas.get(record.schemaId);
      checks.check(schema?.encoding === "ros2msg", `channel ${record.topic}: ros2msg schema`);
      checks.check(record.messageEncoding === "cdr", `channel ${record.topic}: cdr messages`);
      const definition = parse(new TextDecoder().decode(schema.data), { ros2: true });
      readers.set(record.id, { topic: record.topic, reader: new MessageReader(definition) });
    }
    if (record.type === "Message") {
      const { topic, reader } = readers.get(record.channelId);
      let message;
      try {
        message = reader.readMessage(record.data);
      } catch (error) {
        checks.check(false, `${topic} message ${record.sequence} decodes: ${error}`);
        continue;
      }
      checks.check(!reader.lastReadHadTrailingBytes(),
                   `${topic} message ${record.sequence}: no bytes left`);
      if (!messages.has(topic)) messages.set(topic, []);
      messages.get(topic).push(message);
      total++;
    }
  }
  checks.check(stream.done(), "the stream reader reached the footer (the file was closed)");

  const indexed = await McapIndexedReader.Initialize({
    readable: {
      size: async () => BigInt(bytes.byteLength),
      read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
    },
    decompressHandlers,
  });
  let indexedCount = 0;
  for await (const message of indexed.readMessages({ validateCrcs: true })) indexedCount++;
  checks.check(indexedCount === total,
               `indexed reading gives ${indexedCount} messages, streamed ${total}`);
  checks.check(indexed.statistics?.messageCount === BigInt(total),
               "statistics count every message");
  return messages;
}
