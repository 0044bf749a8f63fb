// Reads a run.mcap with @mcap/core's stream reader and checks it against the run's CSV files:
//   node read_mcap.mjs RUN_DIR [VIRTUAL_AGENTS]
// Every record must parse; the header names voroswarm; /scene holds foxglove.SceneUpdate JSON
// with one entity per drone, the last positions those of final_positions.csv; /metrics one
// message per row of metrics.csv with the same H. Prints a one-line summary, exits 1 on a mismatch.
import { McapStreamReader } from "@mcap/core";
import { readFileSync } from "node:fs";
import { join } from "node:path";

const dir = process.argv[2];
const fail = (message) => {
  console.error(`read_mcap: ${message}`);
  process.exit(1);
};
const reader = new McapStreamReader({ validateCrcs: true });
reader.append(readFileSync(join(dir, "run.mcap")));
const schemas = new Map(), channels = new Map(), messages = new Map();
let header, footer, lastScene;
for (let record; (record = reader.nextRecord()); ) {
  if (record.type === "Header") header = record;
  else if (record.type === "Schema") schemas.set(record.id, record);
  else if (record.type === "Channel") channels.set(record.id, record);
  else if (record.type === "Footer") footer = record;
  else if (record.type === "Message") {
    const channel = channels.get(record.channelId);
    if (!channel) fail(`a message on unknown channel ${record.channelId}`);
    const data = JSON.parse(new TextDecoder().decode(record.data));
    if (!messages.has(channel.topic)) messages.set(channel.topic, []);
    messages.get(channel.topic).push({ time: record.logTime, data });
    if (channel.topic === "/scene") lastScene = data;
  }
}
if (!reader.done()) fail("the file did not end with a footer and the magic");
if (!header || !header.library.startsWith("voroswarm")) fail(`header library ${header && header.library}`);
if (!footer) fail("no footer");
const topics = [...channels.values()].map((c) => `${c.topic}:${schemas.get(c.schemaId).name}:${c.messageEncoding}`).sort();
if (topics.join(",") !== "/metrics:voroswarm.Metrics:json,/scene:foxglove.SceneUpdate:json") fail(`channels ${topics}`);
for (const s of schemas.values()) JSON.parse(new TextDecoder().decode(s.data));  // each schema is JSON Schema text

const csv = (name) => readFileSync(join(dir, name), "utf8").trim().split("\n").map((l) => l.split(","));
const final = csv("final_positions.csv").slice(1);
const drones = lastScene.entities.filter((e) => e.id.startsWith("drone "));
if (drones.length !== final.length) fail(`${drones.length} drones in the last scene, ${final.length} in final_positions.csv`);
for (const e of drones) {
  const id = Number(e.id.split(" ")[1]);
  const p = e.spheres[0].pose.position;
  const [, x, y] = final[id].map(Number);
  if (Math.hypot(p.x - x, p.y - y) > 1e-9) fail(`drone ${id} at (${p.x}, ${p.y}), final_positions.csv (${x}, ${y})`);
  if (e.lines.length !== 1 || e.lines[0].points.length < 4) fail(`drone ${id}'s cell`);
  for (const a of e.arrows) {  // the commanded velocity: length |u| · 1 s along its heading
    const q = a.pose.orientation;
    if (Math.abs(q.x) + Math.abs(q.y) > 0 || Math.abs(Math.hypot(q.z, q.w) - 1) > 1e-12) fail(`drone ${id}'s arrow is not a turn about z`);
  }
}
const metrics = csv("metrics.csv");
const H = metrics[0].indexOf("H");
const logged = messages.get("/metrics");
if (logged.length !== metrics.length - 1) fail(`${logged.length} metrics messages, ${metrics.length - 1} rows`);
logged.forEach((m, k) => {
  if (Math.abs(m.data.H - Number(metrics[k + 1][H])) > 1e-9 * Math.abs(m.data.H)) fail(`H at row ${k}`);
});
// With perception, the last scene with the target has every drone's estimate beside it; in
// clusters, the scenes hold the virtual agents.
const idsOf = (scene) => scene.data.entities.map((e) => e.id);
const withTarget = messages.get("/scene").filter((m) => idsOf(m).includes("target"));
const perceiving = withTarget.length > 0;
if (perceiving) {
  const ids = idsOf(withTarget[withTarget.length - 1]);
  const estimates = ids.filter((id) => id.startsWith("estimate ")).length;
  const seen = ids.filter((id) => id.startsWith("drone ")).length;
  if (estimates !== seen) fail(`${estimates} estimates for ${seen} drones`);
}
const arrows = messages.get("/scene").reduce((n, m) => n + m.data.entities.reduce((k, e) => k + e.arrows.length, 0), 0);
if (arrows === 0) fail("no drone ever shows a commanded velocity");
const virtualAgents = idsOf(messages.get("/scene").at(-1)).filter((id) => id.startsWith("virtual agent ")).length;
if (process.argv[3] !== undefined && virtualAgents !== Number(process.argv[3])) fail(`${virtualAgents} virtual agents, expected ${process.argv[3]}`);
const times = [...messages.values()].flat().map((m) => m.time).sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
console.log(`read_mcap: ${messages.get("/scene").length} scenes, ${logged.length} metrics, ${drones.length} drones, ` +
            `${perceiving ? "estimates, " : ""}${virtualAgents} virtual agents, ` +
            `${times[0]}..${times[times.length - 1]} ns`);
