#!/usr/bin/env node
// A tiny dependency-free static file server for the page (the wasm needs HTTP: from file:// the
// module import fails). Serves --dir (default: the repository root) on http://localhost:PORT.
//
//   node scripts/serve.mjs [--dir dist] [--port 8080] [--host 127.0.0.1]
//
// Correct MIME types (application/wasm for streaming compilation, text/javascript for modules),
// no caching (a rebuilt wasm shows on reload), no listing, no path escapes above --dir.
import { createServer } from "node:http";
import { createReadStream, promises as fs } from "node:fs";
import { dirname, extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath } from "node:url";

const repoRoot = resolve(dirname(fileURLToPath(import.meta.url)), "..");

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  if (i >= 0 && i + 1 < process.argv.length) return process.argv[i + 1];
  const eq = process.argv.find((a) => a.startsWith(`--${name}=`));
  return eq ? eq.slice(name.length + 3) : fallback;
}

const root = resolve(repoRoot, option("dir", process.env.SERVE_DIR ?? "."));
const port = Number(option("port", process.env.PORT ?? "8080"));
const host = option("host", process.env.HOST ?? "127.0.0.1");

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".jpeg": "image/jpeg",
  ".gif": "image/gif",
  ".webp": "image/webp",
  ".ico": "image/x-icon",
  ".txt": "text/plain; charset=utf-8",
  ".md": "text/markdown; charset=utf-8",
  ".csv": "text/csv; charset=utf-8",
  ".ts": "text/plain; charset=utf-8",
  ".woff2": "font/woff2",
};

function send(res, status, text) {
  res.writeHead(status, { "Content-Type": "text/plain; charset=utf-8", "Cache-Control": "no-store" });
  res.end(text + "\n");
}

const server = createServer(async (req, res) => {
  if (req.method !== "GET" && req.method !== "HEAD") return send(res, 405, "method not allowed");
  let path;
  try {
    path = decodeURIComponent(new URL(req.url, "http://x").pathname);
  } catch {
    return send(res, 400, "bad request");
  }
  let file = normalize(join(root, path));
  if (file !== root && !file.startsWith(root + sep)) return send(res, 403, "forbidden");
  try {
    let stat = await fs.stat(file);
    if (stat.isDirectory()) {
      if (!path.endsWith("/")) {
        res.writeHead(301, { Location: path + "/" });
        return res.end();
      }
      file = join(file, "index.html");
      stat = await fs.stat(file);
    }
    res.writeHead(200, {
      "Content-Type": MIME[extname(file).toLowerCase()] ?? "application/octet-stream",
      "Content-Length": stat.size,
      "Cache-Control": "no-store",
      "X-Content-Type-Options": "nosniff",
    });
    if (req.method === "HEAD") return res.end();
    createReadStream(file).pipe(res);
  } catch {
    send(res, 404, `not found: ${path}`);
  }
});

server.on("error", (e) => {
  console.error(
    e.code === "EADDRINUSE"
      ? `serve: port ${port} is in use; stop the other server or choose one: PORT=8081 npm start`
      : `serve: ${e.message}`,
  );
  process.exit(1);
});

server.listen(port, host, () => {
  // --port 0 takes any free port; print the one bound.
  console.log(`Serving ${root} at http://localhost:${server.address().port}/  (Ctrl+C to stop)`);
});

for (const signal of ["SIGINT", "SIGTERM"]) process.on(signal, () => process.exit(0));
