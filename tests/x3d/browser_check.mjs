// Opens the exporter's HTML pages in headless Chromium (Debian's, driven by playwright-core) and checks each:
// no console error or page error, a canvas that is not blank, and a humanoid whose pose differs between two
// moments (read from the browser's own scene graph: root translation, hip and knee rotations), and pictures that
// differ; then the page's controls: after Pause the pose holds, and moving the time slider changes it.
//
//   node browser_check.mjs --web <node_modules dir> --pages <dir> --chromium <path> x3dom:scene.html xite:scene.xite.html
//
// Serves <dir> at /pages/ and the node_modules dir at /web/ on 127.0.0.1 (a free port); the pages load their
// scripts from ../web/... A page given as kind:FILE:file is opened from file:// instead, with every network
// request refused (and counted as an error); kind:FILE:offline likewise, and the check is then that the page
// says its player did not load (#stride_status names it) and throws nothing. Prints one JSON line per page
// and exits 1 when any check fails. With
// STRIDE_BROWSER_SHOTS=<dir> it also saves the first picture of each page there (<kind>.png).
import http from "node:http";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";
import { createRequire } from "node:module";

const args = process.argv.slice(2);
const option = (name) => {
  const i = args.indexOf(name);
  if (i < 0 || i + 1 >= args.length) throw new Error(`missing ${name}`);
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
};
const webDir = path.resolve(option("--web"));
const pagesDir = path.resolve(option("--pages"));
const chromiumPath = option("--chromium");
const pages = args.map((a) => a.split(":"));

const require = createRequire(path.join(webDir, "noop.js"));
const { chromium } = require("playwright-core");

const types = { ".html": "text/html", ".js": "text/javascript", ".mjs": "text/javascript", ".css": "text/css",
  ".x3d": "model/x3d+xml", ".png": "image/png", ".json": "application/json", ".wasm": "application/wasm" };
const server = http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, "http://127.0.0.1").pathname);
  if (url === "/favicon.ico") {
    res.writeHead(204);
    res.end();
    return;
  }
  let file = null;
  if (url.startsWith("/pages/")) file = path.join(pagesDir, url.slice(7));
  else if (url.startsWith("/web/")) file = path.join(webDir, url.slice(5));
  const roots = [path.resolve(pagesDir), path.resolve(webDir)];
  if (!file || !roots.some((r) => path.resolve(file).startsWith(r)) || !fs.existsSync(file) ||
      fs.statSync(file).isDirectory()) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { "Content-Type": types[path.extname(file)] || "application/octet-stream" });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const port = server.address().port;

// Minimal PNG decoder (8-bit RGB / RGBA, not interlaced: what Chromium's screenshots are).
function decodePng(buffer) {
  let offset = 8, width = 0, height = 0, colourType = 0;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString("ascii", offset + 4, offset + 8);
    const data = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      colourType = data[9];
    } else if (type === "IDAT") idat.push(data);
    offset += 12 + length;
  }
  const channels = colourType === 6 ? 4 : 3;
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, pixels: out };
}
function pictureStats(png) {
  const img = decodePng(png);
  const colours = new Set();
  let sum = 0, sum2 = 0, n = 0;
  for (let i = 0; i < img.pixels.length; i += img.channels) {
    const r = img.pixels[i], g = img.pixels[i + 1], b = img.pixels[i + 2];
    if (colours.size < 5000) colours.add((r << 16) | (g << 8) | b);
    const l = 0.3 * r + 0.59 * g + 0.11 * b;
    sum += l;
    sum2 += l * l;
    n++;
  }
  const mean = sum / n;
  return { colours: colours.size, deviation: Math.sqrt(Math.max(0, sum2 / n - mean * mean)), img };
}
function pixelsDiffer(a, b) {
  if (a.img.pixels.length !== b.img.pixels.length) return a.img.pixels.length;
  let changed = 0;
  for (let i = 0; i < a.img.pixels.length; i++) if (Math.abs(a.img.pixels[i] - b.img.pixels[i]) > 8) changed++;
  return changed;
}

// The humanoid's pose as the browser's scene graph has it now: root translation, hip and knee rotations.
const readPose = {
  x3dom: () => {
    const out = [];
    for (const name of ["humanoid_root", "l_hip", "l_knee", "r_hip", "r_knee"]) {
      const node = document.querySelector(`[DEF='hanim_${name}']`);
      const vf = node && node._x3domNode && node._x3domNode._vf;
      if (!vf) return null;
      const r = vf.rotation, t = vf.translation;
      out.push(r.x, r.y, r.z, r.w, t.x, t.y, t.z);
    }
    return out;
  },
  xite: () => {
    try {
      const scene = X3D.getBrowser("#stride_canvas").currentScene;
      const out = [];
      for (const name of ["humanoid_root", "l_hip", "l_knee", "r_hip", "r_knee"]) {
        const node = scene.getNamedNode(`hanim_${name}`);
        const r = node.rotation, t = node.translation;
        out.push(r.x, r.y, r.z, r.angle, t.x, t.y, t.z);
      }
      return out;
    } catch (e) {
      return null;
    }
  },
};
const ready = {
  x3dom: () => !!(window.x3dom && x3dom.canvases && x3dom.canvases.length > 0 &&
    document.querySelector("[DEF='hanim_l_knee']") && document.querySelector("[DEF='hanim_l_knee']")._x3domNode),
  xite: () => document.body.dataset.strideLoaded === "true",
};
const canvasSelector = { x3dom: "#stride_x3d canvas", xite: "#stride_canvas" };

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "stride-chromium-"));
let failed = false;
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: chromiumPath,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  viewport: { width: 1100, height: 800 },
});
try {
  for (const [kind, file, how = "served"] of pages) {
    const result = { page: file, kind, how, errors: [] };
    const page = await context.newPage();
    if (how !== "served") {
      await page.route(/^(https?|wss?):/, (route) => {
        result.errors.push(`network request: ${route.request().url()}`);
        return route.abort();
      });
    }
    page.on("console", (m) => {
      if (m.type() === "error") result.errors.push(`console: ${m.text()}`);
    });
    page.on("pageerror", (e) => result.errors.push(`page error: ${e.message}`));
    page.on("requestfailed", (r) => result.errors.push(`request failed: ${r.url()}`));
    const address = how === "served" ? `http://127.0.0.1:${port}/pages/${file}` : `file://${path.join(pagesDir, file)}`;
    await page.goto(address, { waitUntil: "load" });
    if (how === "offline") {
      await page.waitForTimeout(1000);
      result.status = await page.evaluate(() => document.getElementById("stride_status")?.textContent ?? "");
      const pageErrors = result.errors.filter((e) => e.startsWith("page error"));
      result.ok = /did not load/.test(result.status) && pageErrors.length === 0;
      if (!result.ok) failed = true;
      console.log(JSON.stringify(result));
      await page.close();
      continue;
    }
    try {
      await page.waitForFunction(ready[kind], null, { timeout: 30000 });
    } catch (e) {
      result.errors.push(`not ready after 30 s`);
    }
    await page.waitForTimeout(1500);
    const canvas = page.locator(canvasSelector[kind]).first();
    const poseA = await page.evaluate(readPose[kind]);
    const pngA = await canvas.screenshot();
    const shotA = pictureStats(pngA);
    if (process.env.STRIDE_BROWSER_SHOTS) fs.writeFileSync(path.join(process.env.STRIDE_BROWSER_SHOTS, `${kind}.png`), pngA);
    await page.waitForTimeout(900);
    const poseB = await page.evaluate(readPose[kind]);
    const shotB = pictureStats(await canvas.screenshot());
    result.poseA = poseA;
    result.poseB = poseB;
    result.colours = shotA.colours;
    result.deviation = Math.round(shotA.deviation * 10) / 10;
    result.changedPixels = pixelsDiffer(shotA, shotB);
    result.poseDiffers = !!(poseA && poseB && poseA.some((v, i) => Math.abs(v - poseB[i]) > 1e-4));
    result.nonBlank = shotA.colours > 20 && shotA.deviation > 5;
    // The page's controls: paused, the pose holds; the time slider moved, it changes.
    const differ = (a, b) => !!(a && b && a.some((v, i) => Math.abs(v - b[i]) > 1e-4));
    result.controls = await page.evaluate(() => document.body.dataset.strideControls === "true");
    if (result.controls) {
      await page.click("#stride_play");
      await page.waitForTimeout(300);
      const held = await page.evaluate(readPose[kind]);
      await page.waitForTimeout(700);
      result.pausedHolds = !differ(held, await page.evaluate(readPose[kind]));
      const slider = await page.$eval("#stride_time", (e) => Number(e.value));
      await page.$eval("#stride_time", (e, v) => {
        e.value = String(v);
        e.dispatchEvent(new Event("input"));
      }, slider < 500 ? 800 : 200);
      await page.waitForTimeout(500);
      result.sliderMoves = differ(held, await page.evaluate(readPose[kind]));
    }
    result.ok = result.errors.length === 0 && result.nonBlank && result.poseDiffers && result.changedPixels > 50 &&
      result.controls && result.pausedHolds && result.sliderMoves;
    if (!result.ok) failed = true;
    console.log(JSON.stringify(result));
    await page.close();
  }
} finally {
  await context.close();
  server.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
