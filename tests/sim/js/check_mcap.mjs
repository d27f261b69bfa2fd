// check_mcap.mjs — an independent reader of seakeep's MCAP logs.
//
// seakeep writes MCAP with its own Python code; this re-reads a file with Foxglove's
// own TypeScript reader (@mcap/core McapIndexedReader), so a file that passes opens in
// Foxglove too. Checks: summary/chunk indexes parse, zstd chunks decompress with valid
// CRCs, every message is reachable, log times are non-decreasing per topic in log-time
// order, metadata records are readable, and every payload decodes with protobufjs from the
// file's own schema (a FileDescriptorSet), as Foxglove decodes protobuf channels.
// Usage: node check_mcap.mjs FILE.mcap   -> one JSON object on stdout (exit 0),
//        or {"error": "..."} on stdout (exit 1).
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";

const SAMPLES_PER_TOPIC = 3;
// IReadable for McapIndexedReader: offsets/sizes arrive as bigint; read must return
// exactly `size` bytes, so loop over short reads.
function fileReadable(fh) {
  return {
    size: async () => BigInt((await fh.stat()).size),
    read: async (offset, size) => {
      const buf = new Uint8Array(Number(size));
      let done = 0;
      while (done < buf.length) {
        const { bytesRead } = await fh.read(buf, done, buf.length - done, Number(offset) + done);
        if (bytesRead === 0) throw new Error(`short read at offset ${offset}`);
        done += bytesRead;
      }
      return buf;
    },
  };
}

async function check(path) {
  const fh = await open(path, "r");
  try {
    const reader = await McapIndexedReader.Initialize({
      readable: fileReadable(fh),
      // Handlers must be synchronous; fzstd is pure JS (no wasm init, no native build).
      decompressHandlers: { zstd: (buf, size) => zstdDecompress(buf, new Uint8Array(Number(size))) },
    });
    const topicOf = (id) => reader.channelsById.get(id).topic;
    const types = new Map();
    for (const ch of reader.channelsById.values()) {
      const schema = reader.schemasById.get(ch.schemaId);
      if (schema.encoding !== "protobuf") throw new Error(`${ch.topic}: schema encoding ${schema.encoding}`);
      const root = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data));
      types.set(ch.id, root.lookupType(schema.name));
    }
    const decode = (msg) => {
      const type = types.get(msg.channelId);
      return type.toObject(type.decode(msg.data), { longs: Number, defaults: true });
    };
    const messageCounts = {}, timeOrdered = {}, sample = {}, lastTime = {};
    let first, last;
    for (const ch of reader.channelsById.values()) {
      messageCounts[ch.topic] = 0; timeOrdered[ch.topic] = true; sample[ch.topic] = [];
    }
    for await (const msg of reader.readMessages({ validateCrcs: true })) {
      const topic = topicOf(msg.channelId);
      messageCounts[topic] += 1;
      if (lastTime[topic] !== undefined && msg.logTime < lastTime[topic]) timeOrdered[topic] = false;
      lastTime[topic] = msg.logTime;
      if (first === undefined || msg.logTime < first) first = msg.logTime;
      if (last === undefined || msg.logTime > last) last = msg.logTime;
      const value = decode(msg); // every message decodes, not only the sampled ones
      if (sample[topic].length < SAMPLES_PER_TOPIC) sample[topic].push(value);
    }
    const metadata = [];
    for await (const m of reader.readMetadata()) metadata.push(m.name);
    return {
      profile: reader.header.profile,
      library: reader.header.library,
      schemas: [...reader.schemasById.values()].map(({ id, name, encoding }) => ({ id, name, encoding })),
      channels: [...reader.channelsById.values()].map(({ id, topic, schemaId, messageEncoding }) =>
        ({ id, topic, schemaId, messageEncoding })),
      messageCounts,
      chunkCount: reader.chunkIndexes.length,
      chunkCompressions: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
      timeOrdered,
      metadata,
      firstLogTime: first?.toString() ?? null,
      lastLogTime: last?.toString() ?? null,
      sample,
    };
  } finally { await fh.close(); }
}

try {
  if (process.argv.length !== 3) throw new Error("usage: node check_mcap.mjs FILE.mcap");
  console.log(JSON.stringify(await check(process.argv[2])));
} catch (err) {
  console.log(JSON.stringify({ error: String(err?.message ?? err) }));
  process.exit(1);
}
