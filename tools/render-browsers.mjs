// Pictures of one moment of a walk from the web players: opens each page (written with --web-runtime embed)
// from file:// in headless Chromium (Debian's, driven by playwright-core) with every network request refused,
// waits for its player, pauses the page's clock, moves the time slider to SLIDER (0..1000 of the walk),
// binds the viewpoint VIEW and saves the canvas as a PNG.
//
//   node tools/render-browsers.mjs --web <node_modules dir> --chromium <path> --slider SLIDER --view VIEW \
//     x3dom:page.html:out.png xite:page.xite.html:out.png
//
// Exits 1 when a page logs an error, asks for the network or its player does not come up.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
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
const chromiumPath = option("--chromium");
const slider = Number(option("--slider"));
const view = option("--view");
const require = createRequire(path.join(webDir, "noop.js"));
const { chromium } = require("playwright-core");

// The same readiness tests as tests/x3d/browser_check.mjs.
const ready = {
  x3dom: () => !!(window.x3dom && x3dom.canvases && x3dom.canvases.length > 0 &&
    document.querySelector("[DEF='hanim_l_knee']") && document.querySelector("[DEF='hanim_l_knee']")._x3domNode),
  xite: () => document.body.dataset.strideLoaded === "true" && document.body.dataset.strideControls === "true",
};
const canvasSelector = { x3dom: "#stride_x3d canvas", xite: "#stride_canvas" };

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "stride-render-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: chromiumPath,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  viewport: { width: 1100, height: 800 },
});
let failed = false;
try {
  for (const spec of args) {
    const [kind, file, out] = spec.split(":");
    const errors = [];
    const page = await context.newPage();
    await page.route(/^(https?|wss?):/, (route) => {
      errors.push(`network request: ${route.request().url()}`);
      return route.abort();
    });
    // Chromium's software GL reports its own stalls when a picture is read back: not the page's.
    page.on("console", (m) => {
      if (m.type() === "warning" && /GL Driver Message/.test(m.text())) return;
      if (m.type() === "error" || m.type() === "warning") errors.push(`console ${m.type()}: ${m.text()}`);
    });
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    await page.goto(`file://${path.resolve(file)}`, { waitUntil: "load" });
    await page.waitForFunction(ready[kind], null, { timeout: 60000 });
    await page.waitForFunction(() => document.body.dataset.strideControls === "true", null, { timeout: 30000 });
    // Pause, then the moment and the viewpoint; give the player time to draw them.
    await page.click("#stride_play");
    await page.$eval("#stride_view", (e, v) => {
      e.value = v;
      e.dispatchEvent(new Event("change"));
    }, view);
    await page.$eval("#stride_time", (e, v) => {
      e.value = String(v);
      e.dispatchEvent(new Event("input"));
    }, slider);
    await page.waitForTimeout(2500);
    await page.locator(canvasSelector[kind]).first().screenshot({ path: out });
    console.log(JSON.stringify({ page: file, kind, picture: out, errors }));
    if (errors.length) failed = true;
    await page.close();
  }
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
