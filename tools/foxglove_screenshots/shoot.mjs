// Opens Lichtblick (served on 127.0.0.1) in headless Debian Chromium through playwright-core,
// with the MCAP file as a remote file and srocket's layout, and takes one screenshot per seek
// time (Lichtblick's `time` URL parameter: an ISO 8601 instant), the seek times in seconds after
// the file's first message (the launch epoch: srocket writes `/tf_static` at t = 0), read from
// the file's statistics record with Foxglove's own reader `@mcap/core`. Usage:
//   node shoot.mjs <base url> <mcap file> <mcap url> <layout url> <out dir> <t_s>...
import { mkdirSync } from "node:fs";
import { open } from "node:fs/promises";
import { join } from "node:path";
import { McapIndexedReader } from "@mcap/core";
import { chromium } from "playwright-core";

const [base, mcapFile, mcapUrl, layoutUrl, outDir, ...times] = process.argv.slice(2);
const fh = await open(mcapFile, "r");
const size = BigInt((await fh.stat()).size);
const reader = await McapIndexedReader.Initialize({
  readable: {
    size: async () => size,
    read: async (offset, length) => {
      const buf = new Uint8Array(Number(length));
      await fh.read(buf, 0, Number(length), Number(offset));
      return buf;
    },
  },
});
const startNs = reader.statistics?.messageStartTime;
if (startNs === undefined) throw new Error(`${mcapFile}: no statistics record`);
await fh.close();
const epochIso = new Date(Number(startNs / 1_000_000n)).toISOString();
console.log(`${mcapFile}: first message at ${epochIso}`);
mkdirSync(outDir, { recursive: true });
const userDataDir = join(outDir, ".chromium-profile");
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  viewport: { width: 1600, height: 1000 },
  args: [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--use-gl=swiftshader",
  ],
});
const epochMs = Date.parse(epochIso);
// SHOTS_AT_MS="2000,5000,10000": a series of screenshots per seek time, at these times after the
// page started loading (how fast the panels fill), instead of one after SETTLE_MS
const shotsAtMs = (process.env.SHOTS_AT_MS ?? "")
  .split(",")
  .filter((x) => x.trim() !== "")
  .map(Number);
for (const t of times) {
  const at = new Date(epochMs + Number(t) * 1000).toISOString();
  const url =
    `${base}?ds=remote-file&ds.url=${encodeURIComponent(mcapUrl)}` +
    `&layoutUrl=${encodeURIComponent(layoutUrl)}&time=${encodeURIComponent(at)}`;
  const page = await context.newPage();
  page.on("console", (m) => {
    if (m.type() === "error") console.log(`[t=${t}] console: ${m.text()}`);
  });
  const loaded = Date.now();
  await page.goto(url, { waitUntil: "load", timeout: 120_000 });
  const name = `seek_t${String(t).padStart(4, "0")}s`;
  if (shotsAtMs.length > 0) {
    // a series: one screenshot at each of SHOTS_AT_MS after the page started loading
    for (const ms of shotsAtMs) {
      await page.waitForTimeout(Math.max(0, ms - (Date.now() - loaded)));
      const file = join(outDir, `${name}_after${String(ms).padStart(6, "0")}ms.png`);
      await page.screenshot({ path: file });
      console.log(`t = ${t} s, ${Date.now() - loaded} ms after loading: ${file}`);
    }
  } else {
    // let the file's summary load, the layout apply and the panels draw
    await page.waitForTimeout(Number(process.env.SETTLE_MS ?? 20_000));
    const file = join(outDir, `${name}.png`);
    await page.screenshot({ path: file });
    console.log(`t = ${t} s (${at}): ${file}`);
  }
  await page.close();
}
await context.close();
