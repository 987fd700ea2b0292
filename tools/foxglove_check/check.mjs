// Reads an srocket MCAP file the way the viewer does and evaluates the layout's message paths on
// it (see README.md). Bundled by check.sh with Lichtblick's own sources next to it:
// `mcap-support` (the schema parsers the viewer decodes messages with) and `message-path` (the
// parser of the paths that plots, the state panel and the 3D panel's topics use).
import { readFileSync } from "node:fs";
import { McapIndexedReader } from "@mcap/core";
import { decompress } from "fzstd";
import { parseProtobufSchema } from "./mcap-support/parseProtobufSchema.ts";
import { parseJsonSchema } from "./mcap-support/parseJsonSchema.ts";
import { parseMessagePath } from "./message-path/parseMessagePath.ts";

const [mcapPath, layoutPath] = process.argv.slice(2);
const bytes = readFileSync(mcapPath);
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
const reader = await McapIndexedReader.Initialize({
  readable,
  decompressHandlers: { zstd: (buf, size) => decompress(buf, new Uint8Array(Number(size))) },
});
let failures = 0;
const fail = (what) => {
  failures += 1;
  console.log(`FAIL ${what}`);
};

// the decoder of every channel, as the viewer's parseChannel builds them
const decoders = new Map();
const datatypesByTopic = new Map();
const text = new TextDecoder();
for (const ch of reader.channelsById.values()) {
  const schema = reader.schemasById.get(ch.schemaId);
  let parsed;
  if (ch.messageEncoding === "protobuf" && schema.encoding === "protobuf") {
    parsed = parseProtobufSchema(schema.name, schema.data);
  } else if (ch.messageEncoding === "json" && schema.encoding === "jsonschema") {
    const { datatypes, postprocessValue } = parseJsonSchema(
      JSON.parse(text.decode(schema.data)),
      schema.name,
    );
    parsed = { datatypes, deserialize: (d) => postprocessValue(JSON.parse(text.decode(d))) };
  } else {
    fail(`${ch.topic}: encoding ${ch.messageEncoding} / ${schema.encoding}`);
    continue;
  }
  decoders.set(ch.id, { topic: ch.topic, schema: schema.name, ...parsed });
  datatypesByTopic.set(ch.topic, { schema: schema.name, datatypes: parsed.datatypes });
}

// every message decoded
const byTopic = new Map();
for await (const m of reader.readMessages()) {
  const d = decoders.get(m.channelId);
  let msg;
  try {
    msg = d.deserialize(m.data);
  } catch (e) {
    fail(`${d.topic}: message at ${m.logTime} does not decode: ${e}`);
    continue;
  }
  if (!byTopic.has(d.topic)) byTopic.set(d.topic, []);
  byTopic.get(d.topic).push({ logTime: m.logTime, msg });
}
for (const [topic, list] of [...byTopic].sort()) {
  console.log(`decoded ${list.length} ${topic} (${datatypesByTopic.get(topic).schema})`);
}

// timestamps as the viewer sees them: {sec, nsec} equal to the log time
for (const topic of ["/tf", "/tf_static", "/rocket/location", "/rocket/state", "/rocket/plot", "/events/list"]) {
  for (const { logTime, msg } of byTopic.get(topic) ?? []) {
    const stamps = topic === "/tf" ? msg.transforms.map((t) => t.timestamp) : [msg.timestamp];
    for (const t of stamps) {
      if (BigInt(t.sec) * 1000000000n + BigInt(t.nsec) !== logTime) {
        fail(`${topic}: timestamp ${JSON.stringify(t)} != log time ${logTime}`);
        break;
      }
    }
  }
}
// the frames the 3D panel needs: earth -> map static, map -> base_link and map -> rocket_enu
// together in every /tf message
const st = byTopic.get("/tf_static")?.[0]?.msg;
if (st?.parent_frame_id !== "earth" || st?.child_frame_id !== "map") fail("/tf_static earth -> map");
for (const { logTime, msg } of byTopic.get("/tf") ?? []) {
  const kids = msg.transforms.map((t) => `${t.parent_frame_id}->${t.child_frame_id}`).join(",");
  if (kids !== "map->base_link,map->rocket_enu") {
    fail(`/tf at ${logTime}: ${kids}`);
    break;
  }
}

// the per-state scene as the 3D panel gets it: the rocket model frame-locked in base_link and
// the trail's last segment, two points in map
for (const { logTime, msg } of byTopic.get("/rocket/scene") ?? []) {
  const rocket = msg.entities.find((e) => e.id === "rocket");
  const head = msg.entities.find((e) => e.id === "trajectory_head");
  const ok =
    rocket?.frame_id === "base_link" &&
    rocket.frame_locked === true &&
    rocket.cylinders.length >= 1 &&
    rocket.cylinders.every((c) => c.size.z > 0 && c.color.a > 0) &&
    rocket.lines.length === 1 &&
    rocket.lines[0].scale_invariant === true &&
    head?.frame_id === "map" &&
    head.lines.length === 1 &&
    head.lines[0].points.length === 2;
  if (!ok) {
    fail(`/rocket/scene at ${logTime}: ${JSON.stringify(msg).slice(0, 400)}`);
    break;
  }
}

// the rocket's label, once, frame-locked in rocket_enu, of fixed size on the screen
const marker = byTopic.get("/rocket/marker")?.[0]?.msg?.entities?.[0];
if (marker?.frame_id !== "rocket_enu" || marker.texts?.[0]?.scale_invariant !== true) {
  fail(`/rocket/marker: ${JSON.stringify(marker).slice(0, 300)}`);
}
// the event list: the k-th message lists the first k events of /events, in the columns'
// order time, event, detail (a Table panel's columns follow the decoded keys)
const logs = byTopic.get("/events") ?? [];
const lists = byTopic.get("/events/list") ?? [];
if (lists.length !== logs.length) fail(`${lists.length} /events/list for ${logs.length} /events`);
lists.forEach(({ msg }, k) => {
  const rows = msg.events;
  if (rows.length !== k + 1) fail(`/events/list ${k}: ${rows.length} rows`);
  const keys = Object.keys(rows[0] ?? {}).join(",");
  if (keys !== "time,event,detail") fail(`/events/list ${k}: columns ${keys}`);
  const last = rows[rows.length - 1];
  if (!logs[k]?.msg.message.includes(last.event)) fail(`/events/list ${k}: ${last.event} not logged`);
});

// every message path of the layout: the strings that start with a topic, and the 3D panel's
// topic keys (not its `publish` settings: the topics a click would publish on)
const layout = JSON.parse(readFileSync(layoutPath, "utf8"));
const paths = new Set();
const walk = (v) => {
  if (typeof v === "string" && /^\/[A-Za-z]/.test(v)) paths.add(v);
  else if (Array.isArray(v)) v.forEach(walk);
  else if (v && typeof v === "object") {
    for (const [k, x] of Object.entries(v)) {
      if (k === "publish") continue;
      if (/^\/[A-Za-z]/.test(k)) paths.add(k);
      walk(x);
    }
  }
};
walk(layout);

const get = (v, names) => names.reduce((o, n) => (o == undefined ? undefined : o[n]), v);
const compare = (a, op, b) => {
  const x = typeof a === "bigint" || typeof b === "bigint" ? [BigInt(a), BigInt(b)] : [a, b];
  switch (op) {
    case "==": return x[0] === x[1];
    case "!=": return x[0] !== x[1];
    case "<": return x[0] < x[1];
    case "<=": return x[0] <= x[1];
    case ">": return x[0] > x[1];
    case ">=": return x[0] >= x[1];
  }
  return false;
};
// the field's type in the viewer's datatypes (what the path editors check a path against)
const fieldType = (datatypes, type, name) =>
  datatypes.get(type)?.definitions.find((f) => f.name === name && !f.isConstant);

for (const p of [...paths].sort()) {
  const parsed = parseMessagePath(p);
  if (parsed == undefined) {
    fail(`${p}: the message-path parser rejects it`);
    continue;
  }
  const list = byTopic.get(parsed.topicName);
  if (list == undefined) {
    fail(`${p}: no topic ${parsed.topicName} in the file`);
    continue;
  }
  // the path against the datatypes
  const { schema, datatypes } = datatypesByTopic.get(parsed.topicName);
  let type = schema;
  let leaf;
  for (const part of parsed.messagePath) {
    if (part.type === "name") {
      const f = fieldType(datatypes, type, part.name);
      if (f == undefined) {
        fail(`${p}: ${type} has no field ${part.name}`);
        type = undefined;
        break;
      }
      leaf = f;
      type = f.isComplex ? f.type : undefined;
    } else if (part.type === "filter") {
      for (const n of part.path) {
        if (fieldType(datatypes, type, n) == undefined) fail(`${p}: filter field ${n} not in ${type}`);
      }
    }
  }
  // evaluated on every message
  let values = [];
  for (const { msg } of list) {
    let v = msg;
    let keep = true;
    for (const part of parsed.messagePath) {
      if (part.type === "name") v = v?.[part.name];
      else if (part.type === "filter") keep &&= compare(get(v, part.path), part.operator, part.value);
      else if (part.type === "slice") v = Array.isArray(v) ? v.slice(part.start, part.end + 1) : undefined;
    }
    if (keep) values.push(v);
  }
  const parts = parsed.messagePath
    .map((x) => (x.type === "name" ? `.${x.name}` : x.type === "filter" ? `{${x.repr}}` : "[slice]"))
    .join("");
  let summary = `${values.length} of ${list.length} messages`;
  if (parsed.messagePath.length > 0) {
    const nums = values.filter((v) => typeof v === "number" && Number.isFinite(v));
    const arrays = values.filter((v) => Array.isArray(v) && v.length > 0);
    if (values.length === 0) fail(`${p}: selects no message`);
    else if (leaf?.isArray && arrays.length === values.length) {
      const n = arrays.map((a) => a.length);
      summary += `, arrays of ${Math.min(...n)} to ${Math.max(...n)} ${leaf.type}`;
    } else if (nums.length !== values.length) fail(`${p}: ${values.length - nums.length} values not finite numbers`);
    else summary += `, ${leaf?.type} from ${Math.min(...nums).toPrecision(6)} to ${Math.max(...nums).toPrecision(6)}`;
  }
  console.log(`path ${p}: topic ${parsed.topicName}${parts ? ", parts " + parts : ""}; ${summary}`);
}
// the two Q plots split the messages of their topic (and of /rocket/state): every one in
// exactly one of them
for (const topic of ["/rocket/plot", "/rocket/state"]) {
  const up = parseMessagePath(`${topic}{leg==0}.dynamic_pressure_kpa`);
  const down = parseMessagePath(`${topic}{leg==1}.dynamic_pressure_kpa`);
  const states = byTopic.get(topic) ?? [];
  const inLeg = (f) => states.filter(({ msg }) => compare(get(msg, f.path), f.operator, f.value)).length;
  const nUp = inLeg(up.messagePath[0]);
  const nDown = inLeg(down.messagePath[0]);
  console.log(`leg filters on ${topic}: ${nUp} ascent + ${nDown} descent of ${states.length}`);
  if (nUp + nDown !== states.length || nUp === 0 || nDown === 0) fail(`leg filters do not split ${topic}`);
}
console.log(failures === 0 ? "OK" : `${failures} failures`);
process.exit(failures === 0 ? 0 : 1);
