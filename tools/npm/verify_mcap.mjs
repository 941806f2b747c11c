#!/usr/bin/env node
// Independent MCAP check for fahvsim tests: reads FILE with @mcap/core and
// decodes every message with @foxglove/rosmsg (ros2msg schemas) and
// @foxglove/rosmsg2-serialization (CDR), then prints JSON:
//   { file, mode, metadata: [{ name, metadata: { KEY: VALUE } }], profile, library, messageCount, topics: { TOPIC: {
//       schema, messageEncoding, count, first: [...], last: [...], messages?: [...] } } }
// Each decoded message is { sequence, logTime, publishTime, data }. uint64/int64
// values are JSON numbers when exactly representable, else decimal strings;
// typed arrays become arrays.
//
//   node verify_mcap.mjs FILE            indexed read (summary, chunk indexes)
//   node verify_mcap.mjs FILE --recover  streaming read up to the last complete record
//   options: --all (every decoded message), --first N / --last N (default 3)
//
// Chunk compression: "" and "lz4" are decoded here (LZ4 frame decoder below);
// "zstd" goes through the `zstd` program (Debian package zstd), since Node 20's
// zlib has no zstd. Only Node built-ins besides the three npm packages.
import { open, readFile } from "node:fs/promises";
import { execFileSync } from "node:child_process";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

function usage(msg) {
  process.stderr.write(`verify_mcap: ${msg}\nusage: node verify_mcap.mjs FILE [--recover] [--all] [--first N] [--last N]\n`);
  process.exit(2);
}

const args = process.argv.slice(2);
const opts = { recover: false, all: false, first: 3, last: 3, file: undefined };
for (let i = 0; i < args.length; ++i) {
  const a = args[i];
  if (a === "--recover") opts.recover = true;
  else if (a === "--all") opts.all = true;
  else if (a === "--first" || a === "--last") {
    const n = Number(args[++i]);
    if (!Number.isInteger(n) || n < 0) usage(`${a} needs a non-negative integer`);
    opts[a.slice(2)] = n;
  } else if (a.startsWith("--")) usage(`unknown option ${a}`);
  else if (opts.file === undefined) opts.file = a;
  else usage(`unexpected argument ${a}`);
}
if (opts.file === undefined) usage("missing FILE");

// ---- LZ4 frame format decoder (lz4.org frame and block format descriptions).
function lz4Block(src, dst, outPos) {
  let i = 0;
  let o = outPos;
  while (i < src.length) {
    const token = src[i++];
    let lit = token >> 4;
    if (lit === 15) {
      let b;
      do { b = src[i++]; lit += b; } while (b === 255);
    }
    dst.set(src.subarray(i, i + lit), o);
    i += lit;
    o += lit;
    if (i >= src.length) break; // last sequence: literals only
    const offset = src[i] | (src[i + 1] << 8);
    i += 2;
    if (offset === 0 || offset > o) throw new Error("lz4: invalid match offset");
    let len = token & 15;
    if (len === 15) {
      let b;
      do { b = src[i++]; len += b; } while (b === 255);
    }
    len += 4;
    for (let k = 0; k < len; ++k, ++o) dst[o] = dst[o - offset];
  }
  return o;
}

function lz4Frame(buf, size) {
  const dst = new Uint8Array(Number(size));
  const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  let p = 0;
  let o = 0;
  while (p < buf.length) {
    if (dv.getUint32(p, true) !== 0x184d2204) throw new Error("lz4: bad frame magic");
    const flg = buf[p + 4];
    p += 6; // magic, FLG, BD
    if (flg & 0x08) p += 8; // content size
    if (flg & 0x01) p += 4; // dictionary id
    p += 1; // header checksum
    const blockChecksum = (flg & 0x10) !== 0;
    for (;;) {
      const bsize = dv.getUint32(p, true);
      p += 4;
      if (bsize === 0) break;
      const n = bsize & 0x7fffffff;
      const block = buf.subarray(p, p + n);
      if (bsize & 0x80000000) { dst.set(block, o); o += n; } else o = lz4Block(block, dst, o);
      p += n + (blockChecksum ? 4 : 0);
    }
    if (flg & 0x04) p += 4; // content checksum
  }
  if (o !== dst.length) throw new Error(`lz4: decoded ${o} bytes, expected ${dst.length}`);
  return dst;
}

function zstdCli(buf, size) {
  try {
    const out = execFileSync("zstd", ["-d", "-c", "-q"], { input: buf, maxBuffer: Number(size) + 65536 });
    return new Uint8Array(out.buffer, out.byteOffset, out.byteLength);
  } catch (e) {
    if (e.code === "ENOENT") throw new Error("zstd-compressed chunks need the zstd program (apt-get install zstd)");
    throw e;
  }
}

const decompressHandlers = { lz4: lz4Frame, zstd: zstdCli };

// ---- decoding
function plain(v) {
  if (typeof v === "bigint") return Number.isSafeInteger(Number(v)) ? Number(v) : v.toString();
  if (ArrayBuffer.isView(v)) return Array.from(v, plain);
  if (Array.isArray(v)) return v.map(plain);
  if (v && typeof v === "object") {
    const o = {};
    for (const [k, x] of Object.entries(v)) o[k] = plain(x);
    return o;
  }
  return v;
}

const textDecoder = new TextDecoder();
const readers = new Map(); // schema id -> MessageReader
const topics = {};
const schemas = new Map();
const channels = new Map();

function addChannel(ch) {
  channels.set(ch.id, ch);
  const schema = schemas.get(ch.schemaId);
  if (!topics[ch.topic])
    topics[ch.topic] = { schema: schema?.name ?? "", messageEncoding: ch.messageEncoding, count: 0, first: [], last: [], messages: opts.all ? [] : undefined };
}

function readerFor(schemaId) {
  let r = readers.get(schemaId);
  if (!r) {
    const schema = schemas.get(schemaId);
    if (!schema) throw new Error(`no schema with id ${schemaId}`);
    if (schema.encoding !== "ros2msg") throw new Error(`schema ${schema.name} has encoding ${schema.encoding}, not ros2msg`);
    r = new MessageReader(parse(textDecoder.decode(schema.data), { ros2: true }));
    readers.set(schemaId, r);
  }
  return r;
}

let total = 0;
function onMessage(m) {
  const ch = channels.get(m.channelId);
  if (!ch) throw new Error(`message on unknown channel ${m.channelId}`);
  if (ch.messageEncoding !== "cdr") throw new Error(`channel ${ch.topic} has encoding ${ch.messageEncoding}, not cdr`);
  const t = topics[ch.topic];
  const decoded = {
    sequence: m.sequence,
    logTime: plain(m.logTime),
    publishTime: plain(m.publishTime),
    data: plain(readerFor(ch.schemaId).readMessage(m.data)),
  };
  ++t.count;
  ++total;
  if (t.messages) t.messages.push(decoded);
  if (t.first.length < opts.first) t.first.push(decoded);
  if (opts.last > 0) {
    t.last.push(decoded);
    if (t.last.length > opts.last) t.last.shift();
  }
}

async function readIndexed(file) {
  const fh = await open(file, "r");
  try {
    const { size } = await fh.stat();
    const readable = {
      size: async () => BigInt(size),
      read: async (offset, length) => {
        const buf = new Uint8Array(Number(length));
        const { bytesRead } = await fh.read(buf, 0, buf.length, Number(offset));
        if (bytesRead !== buf.length) throw new Error(`short read at ${offset}`);
        return buf;
      },
    };
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    for (const s of reader.schemasById.values()) schemas.set(s.id, s);
    for (const c of reader.channelsById.values()) addChannel(c);
    for await (const m of reader.readMessages()) onMessage(m);
    const metadata = [];
    for await (const m of reader.readMetadata()) metadata.push({ name: m.name, metadata: Object.fromEntries(m.metadata) });
    return { mode: "indexed", metadata, profile: reader.header.profile, library: reader.header.library, complete: true,
      chunkCount: reader.chunkIndexes.length, statistics: plain(reader.statistics ?? null) };
  } finally {
    await fh.close();
  }
}

async function readStream(file) {
  const bytes = await readFile(file);
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true, includeChunks: true });
  reader.append(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  let header = {};
  let chunks = 0;
  const metadata = [];
  for (let rec; (rec = reader.nextRecord()); ) {
    switch (rec.type) {
      case "Header": header = rec; break;
      case "Schema": schemas.set(rec.id, rec); break;
      case "Channel": if (!channels.has(rec.id)) addChannel(rec); break;
      case "Message": onMessage(rec); break;
      case "Chunk": ++chunks; break;
      case "Metadata": metadata.push({ name: rec.name, metadata: Object.fromEntries(rec.metadata) }); break;
      default: break;
    }
  }
  return { mode: "stream", metadata, profile: header.profile, library: header.library, complete: reader.done(), chunkCount: chunks };
}

try {
  const info = opts.recover ? await readStream(opts.file) : await readIndexed(opts.file);
  for (const t of Object.values(topics)) if (!t.messages) delete t.messages;
  process.stdout.write(JSON.stringify({ file: opts.file, ...info, messageCount: total, topics }, null, 1) + "\n");
} catch (e) {
  process.stderr.write(`verify_mcap: cannot read '${opts.file}': ${e.message}\n`);
  process.exit(1);
}
