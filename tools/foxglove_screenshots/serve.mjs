// A static file server for the screenshots: 127.0.0.1 only, HTTP Range requests (Lichtblick's
// remote-file source reads an MCAP file by byte ranges) and CORS headers; `<extra directory>`
// is served under `/srocket/` (the MCAP file and the layout). Usage:
//   node serve.mjs <root directory> <port> <extra directory>
import { createReadStream, statSync } from "node:fs";
import { createServer } from "node:http";
import { extname, join, normalize } from "node:path";

const [root, port, extra] = [process.argv[2], Number(process.argv[3] ?? 8765), process.argv[4]];
const logRanges = process.env.LOG_RANGES === "1";
const types = {
  ".html": "text/html",
  ".js": "text/javascript",
  ".css": "text/css",
  ".json": "application/json",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".woff2": "font/woff2",
};

createServer((req, res) => {
  const url = new URL(req.url, "http://127.0.0.1");
  let rel = normalize(decodeURIComponent(url.pathname)).replace(/^(\.\.[/\\])+/, "");
  if (rel.endsWith("/")) rel += "index.html";
  const path =
    extra && rel.startsWith("/srocket/") ? join(extra, rel.slice(9)) : join(root, rel);
  let st;
  try {
    st = statSync(path);
    if (!st.isFile()) throw new Error("not a file");
  } catch {
    res.writeHead(404).end();
    return;
  }
  const headers = {
    "Content-Type": types[extname(path)] ?? "application/octet-stream",
    "Accept-Ranges": "bytes",
    "Access-Control-Allow-Origin": "*",
    "Access-Control-Allow-Headers": "Range",
    "Access-Control-Expose-Headers": "Content-Length, Content-Range, Accept-Ranges",
  };
  if (req.method === "OPTIONS") {
    res.writeHead(204, headers).end();
    return;
  }
  const m = /^bytes=(\d*)-(\d*)$/.exec(req.headers.range ?? "");
  if (logRanges && rel.startsWith("/srocket/")) {
    // LOG_RANGES=1: how the viewer reads the file (time, path, byte range)
    console.log(`${new Date().toISOString()} ${req.method} ${rel} ${req.headers.range ?? "all"}`);
  }
  if (m) {
    const start = m[1] === "" ? Math.max(0, st.size - Number(m[2])) : Number(m[1]);
    const end = m[1] !== "" && m[2] !== "" ? Math.min(Number(m[2]), st.size - 1) : st.size - 1;
    if (start > end || start >= st.size) {
      res.writeHead(416, { ...headers, "Content-Range": `bytes */${st.size}` }).end();
      return;
    }
    res.writeHead(206, {
      ...headers,
      "Content-Range": `bytes ${start}-${end}/${st.size}`,
      "Content-Length": end - start + 1,
    });
    if (req.method === "HEAD") return res.end();
    createReadStream(path, { start, end }).pipe(res);
    return;
  }
  res.writeHead(200, { ...headers, "Content-Length": st.size });
  if (req.method === "HEAD") return res.end();
  createReadStream(path).pipe(res);
}).listen(port, "127.0.0.1", () => console.log(`serving ${root} on http://127.0.0.1:${port}/`));
