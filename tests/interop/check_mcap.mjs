// Interop oracle: reads an MCAP file written by vtt with @mcap/core (both the streaming reader and
// the indexed reader, CRCs validated), decodes every message with @foxglove/rosmsg2-serialization
// from the ros2msg schema text stored in the file (parsed by @foxglove/rosmsg), and compares every
// field with the values vtt says it sent (expected JSON written by the C++ side).
//
// usage: node check_mcap.mjs FILE.mcap EXPECTED.json
// Prints one line per mismatch and a closing "N passed, M failed"; exits non-zero on any failure.
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader, TempBuffer } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

const [mcapPath, expectedPath] = process.argv.slice(2);
if (!mcapPath || !expectedPath) {
  console.error("usage: node check_mcap.mjs FILE.mcap EXPECTED.json");
  process.exit(2);
}

// 64-bit integers do not survive JSON.parse as numbers: keep long integer literals as strings.
const expectedText = readFileSync(expectedPath, "utf8").replace(
  /([:\[,])(-?\d{16,})(?=[,\]}])/g,
  '$1"$2"',
);
const expected = JSON.parse(expectedText);
const bytes = new Uint8Array(readFileSync(mcapPath));

let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) {
    passed++;
  } else {
    failed++;
    console.log(`MISMATCH ${what}`);
  }
}

// Deep comparison of a decoded value with the expected JSON value; reports the first difference.
function same(actual, want, path) {
  if (typeof actual === "bigint") {
    return String(actual) === String(want) ? null : `${path}: ${actual} != ${want}`;
  }
  if (ArrayBuffer.isView(actual)) {
    actual = Array.from(actual);
  }
  if (typeof want === "string" && typeof actual === "number") {
    if (want === "inf" || want === "-inf" || want === "nan") {
      const w = want === "inf" ? Infinity : want === "-inf" ? -Infinity : NaN;
      return Object.is(actual, w) ? null : `${path}: ${actual} != ${want}`;
    }
    return String(actual) === want ? null : `${path}: ${actual} != ${want}`;
  }
  if (Array.isArray(want)) {
    if (!Array.isArray(actual)) return `${path}: not an array`;
    if (actual.length !== want.length) return `${path}: length ${actual.length} != ${want.length}`;
    for (let i = 0; i < want.length; i++) {
      const d = same(actual[i], want[i], `${path}[${i}]`);
      if (d) return d;
    }
    return null;
  }
  if (want !== null && typeof want === "object") {
    if (actual === null || typeof actual !== "object") return `${path}: not a message`;
    const keys = Object.keys(want);
    const got = Object.keys(actual);
    if (got.length !== keys.length) return `${path}: fields [${got}] != [${keys}]`;
    for (const k of keys) {
      const d = same(actual[k], want[k], `${path}.${k}`);
      if (d) return d;
    }
    return null;
  }
  return Object.is(actual, want) ? null : `${path}: ${actual} != ${want}`;
}

// True when every string in a decoded value is ASCII. @foxglove/cdr's writer sizes strings by
// UTF-16 code units, not UTF-8 bytes, so it cannot re-encode other strings (vtt's encoder can).
function asciiOnly(v) {
  if (typeof v === "string") return /^[\x00-\x7f]*$/.test(v);
  if (Array.isArray(v)) return v.every(asciiOnly);
  if (v !== null && typeof v === "object" && !ArrayBuffer.isView(v)) return Object.values(v).every(asciiOnly);
  return true;
}

let reencoded = 0;
let notReencodable = 0;

function decodeAll(schemas, channels, messages, reader) {
  const decoders = new Map();
  const encoders = new Map();
  const byTopic = new Map();
  for (const m of messages) {
    const channel = channels.get(m.channelId);
    const schema = schemas.get(channel.schemaId);
    if (!decoders.has(channel.id)) {
      check(schema.encoding === "ros2msg", `${reader} ${channel.topic}: schema encoding ${schema.encoding}`);
      check(channel.messageEncoding === "cdr", `${reader} ${channel.topic}: message encoding ${channel.messageEncoding}`);
      const text = new TextDecoder().decode(schema.data);
      const definitions = parse(text, { ros2: true });
      decoders.set(channel.id, new MessageReader(definitions));
      encoders.set(channel.id, new MessageWriter(definitions));
    }
    const decoded = decoders.get(channel.id).readMessage(m.data);
    // Byte-for-byte: the independent encoder, given the decoded values, writes vtt's exact bytes.
    if (reader === "stream") {
      if (asciiOnly(decoded)) {
        const bytes = encoders.get(channel.id).writeMessage(decoded);
        check(Buffer.from(bytes).equals(Buffer.from(m.data)),
          `bytes ${channel.topic}: re-encoded ${bytes.length} bytes differ from the ${m.data.length} recorded`);
        reencoded++;
      } else {
        notReencodable++;
      }
    }
    if (!byTopic.has(channel.topic)) byTopic.set(channel.topic, { type: schema.name, channel, values: [] });
    byTopic.get(channel.topic).values.push(decoded);
  }
  return byTopic;
}

function compare(byTopic, reader) {
  check(byTopic.size === expected.topics.length, `${reader}: ${byTopic.size} topics, expected ${expected.topics.length}`);
  for (const want of expected.topics) {
    const got = byTopic.get(want.topic);
    if (!got) {
      check(false, `${reader} ${want.topic}: no messages in the file`);
      continue;
    }
    check(got.type === want.type, `${reader} ${want.topic}: schema ${got.type} != ${want.type}`);
    check("offered_qos_profiles" in Object.fromEntries(got.channel.metadata),
      `${reader} ${want.topic}: no offered_qos_profiles metadata`);
    check(got.values.length === want.values.length,
      `${reader} ${want.topic}: ${got.values.length} messages, expected ${want.values.length}`);
    want.values.forEach((value, i) => {
      const d = same(got.values[i], value, `${want.topic}#${i}`);
      check(d === null, `${reader} ${d}`);
    });
  }
}

// 1. Streaming reader: every record in file order, chunk CRCs validated.
{
  const reader = new McapStreamReader({ validateCrcs: true });
  reader.append(bytes);
  const schemas = new Map();
  const channels = new Map();
  const messages = [];
  let header;
  let footer;
  for (let r; (r = reader.nextRecord()); ) {
    if (r.type === "Header") header = r;
    if (r.type === "Schema") schemas.set(r.id, r);
    if (r.type === "Channel") channels.set(r.id, r);
    if (r.type === "Message") messages.push(r);
    if (r.type === "Footer") footer = r;
  }
  check(reader.done(), "stream: reader did not reach a valid end of file");
  check(header?.profile === "ros2", `stream: profile ${header?.profile}`);
  check(footer !== undefined, "stream: no footer");
  compare(decodeAll(schemas, channels, messages, "stream"), "stream");
}

// 2. Indexed reader: summary, chunk indexes and message indexes, in log-time order.
{
  const reader = await McapIndexedReader.Initialize({ readable: new TempBuffer(bytes) });
  check(reader.header.profile === "ros2", `indexed: profile ${reader.header.profile}`);
  const messages = [];
  for await (const m of reader.readMessages({ validateCrcs: true })) messages.push(m);
  check(reader.statistics !== undefined && reader.statistics.messageCount === BigInt(messages.length),
    `indexed: statistics count ${reader.statistics?.messageCount} vs ${messages.length} read`);
  // Compare in file order per topic: the expected values are in send order, and log times rise.
  compare(decodeAll(reader.schemasById, reader.channelsById, messages, "indexed"), "indexed");
}

console.log(`re-encoded byte for byte: ${reencoded} messages (${notReencodable} with non-ASCII strings not re-encodable by @foxglove/cdr)`);
check(reencoded > 0, "no message could be re-encoded");
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
