// Reads a vecsra MCAP recording with Foxglove's own TypeScript MCAP reader (@mcap/core, CRCs
// checked) and decodes every message with the schema the file publishes for its channel:
// protobuf messages with protobufjs from the published FileDescriptorSet (as Foxglove does),
// JSON messages against the published JSON Schema's required fields. Prints one JSON line:
// {"messages": N, "topics": {topic: {"schema", "encoding", "messages"}}, "frames": [...]}.
// Exits 1 with the reason on stderr at the first message that does not decode.
import { readFileSync } from "node:fs";
import { McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";

const fail = (why) => {
  process.stderr.write(`${why}\n`);
  process.exit(1);
};
const path = process.argv[2];
if (!path) fail("usage: node check.mjs FILE.mcap");

const reader = new McapStreamReader({
  validateCrcs: true,
  decompressHandlers: {
    zstd: (data, size) => decompress(data, new Uint8Array(Number(size))),
  },
});
reader.append(readFileSync(path));
const schemas = new Map();
const channels = new Map();
const decoders = new Map();
const topics = {};
const frames = new Set();
let messages = 0;
let footer = false;

const decoderOf = (channel) => {
  const schema = schemas.get(channel.schemaId);
  if (!schema) fail(`channel ${channel.topic} has no schema`);
  const key = `${schema.id}/${channel.messageEncoding}`;
  if (decoders.has(key)) return decoders.get(key);
  let decode;
  if (schema.encoding === "protobuf" && channel.messageEncoding === "protobuf") {
    const set = descriptor.FileDescriptorSet.decode(schema.data);
    const type = protobuf.Root.fromDescriptor(set).lookupType(schema.name);
    decode = (data) => {
      const msg = type.decode(data);
      const err = type.verify(msg);
      if (err) throw new Error(err);
      return type.toObject(msg, { defaults: true });
    };
  } else if (schema.encoding === "jsonschema" && channel.messageEncoding === "json") {
    const js = JSON.parse(new TextDecoder().decode(schema.data));
    decode = (data) => {
      const msg = JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(data));
      for (const r of js.required ?? []) {
        if (!(r in msg)) throw new Error(`\`${r}\` is required by ${schema.name}`);
      }
      return msg;
    };
  } else {
    fail(`${channel.topic}: unknown encodings ${schema.encoding}/${channel.messageEncoding}`);
  }
  decoders.set(key, decode);
  return decode;
};

for (;;) {
  let record;
  try {
    record = reader.nextRecord();
  } catch (e) {
    fail(`not a valid MCAP file: ${e.message}`);
  }
  if (!record) break;
  switch (record.type) {
    case "Schema":
      schemas.set(record.id, record);
      break;
    case "Channel":
      channels.set(record.id, record);
      break;
    case "Message": {
      const channel = channels.get(record.channelId);
      if (!channel) fail(`message on unknown channel ${record.channelId}`);
      let msg;
      try {
        msg = decoderOf(channel)(record.data);
      } catch (e) {
        fail(`${channel.topic}, message ${record.sequence}: ${e.message}`);
      }
      // protobufjs keeps the schema's field names (child_frame_id).
      for (const t of msg.transforms ?? []) frames.add(t.child_frame_id);
      if (msg.child_frame_id) frames.add(msg.child_frame_id);
      const schema = schemas.get(channel.schemaId);
      const t = (topics[channel.topic] ??= { schema: schema.name, encoding: channel.messageEncoding, messages: 0 });
      t.messages += 1;
      messages += 1;
      break;
    }
    case "Footer":
      footer = true;
      break;
    default:
      break;
  }
}
if (!footer || !reader.done()) fail("the file ends before its footer");
process.stdout.write(`${JSON.stringify({ messages, topics, frames: [...frames].sort() })}\n`);
