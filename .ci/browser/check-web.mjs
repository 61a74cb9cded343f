// Opens the web build (dist/web) in Debian's headless Chromium, driven by Playwright, served
// from 127.0.0.1, and fails unless the explorer works there as on the desktop:
//   1. the first heatmap comes on screen (viridis colours in the canvas); how long it took is
//      printed, and only a page that shows none within 30 s fails, so that a busy machine
//      gives the same verdict as a quiet one;
//   2. a slider driven by the keyboard (Tab to it, then the arrow keys) changes α or δ, the
//      heatmap and the address bar's link;
//   3. Export (Ctrl+E, kept from the browser's own action, then Enter) gives a download that
//      decodes as a PNG of the grid's size;
//   4. the link (from Copy link, Ctrl+Shift+L) opened in a fresh browser profile shows the
//      same parameters and the same heatmap, and the page opened again without a link keeps
//      the settings (local storage);
//   5. a normal map, a mesh and a technique file dropped on the page load (the preview, then
//      the heatmap, change);
//   6. nothing panics, and the console has no error and no warning from the app.
// Writes a screenshot of a Figure 1 link, and one after the drops (SCREENSHOT-dropped.png).
//
// Usage: node check-web.mjs SITE_DIR SCREENSHOT.png
import { chromium } from "playwright-core";
import { createServer } from "node:http";
import { readFile, writeFile, mkdtemp, rm } from "node:fs/promises";
import { join, extname, resolve, basename } from "node:path";
import { tmpdir } from "node:os";
import { fileURLToPath } from "node:url";

const [site, screenshot] = process.argv.slice(2);
if (!site || !screenshot) {
  console.error("usage: node check-web.mjs SITE_DIR SCREENSHOT.png");
  process.exit(2);
}

// A static server, as any host serves the site; .wasm must be application/wasm for streaming.
const types = {
  ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm",
  ".png": "image/png",
};
const server = createServer(async (req, res) => {
  const path = new URL(req.url, "http://127.0.0.1").pathname;
  const file = resolve(site, "." + (path === "/" ? "/index.html" : path));
  if (!file.startsWith(resolve(site))) { res.writeHead(403).end(); return; }
  try {
    const body = await readFile(file);
    res.writeHead(200, { "content-type": types[extname(file)] || "application/octet-stream" });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const origin = `http://127.0.0.1:${server.address().port}`;

const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
const browser = await chromium.launch({
  executablePath,
  args: [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--no-first-run",
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
  ],
});
const problems = [];
const fail = (p) => problems.push(p);
const viewport = { width: 1360, height: 860 };
const downloads = await mkdtemp(join(tmpdir(), "check-web-"));

// A page, in a fresh profile (its own local storage) unless given one, watched for panics and
// errors.
async function open(url, profile = null) {
  const context = profile || await browser.newContext({
    viewport, acceptDownloads: true, permissions: ["clipboard-read", "clipboard-write"],
  });
  const page = await context.newPage();
  page.on("console", (m) => {
    const t = m.text();
    if (/panicked/.test(t)) fail(`panic: ${t}`);
    else if (m.type() === "error") fail(`console error: ${t}`);
    else if (m.type() === "warning" && /terminator|wasm|Wasm/.test(t)) fail(`console warning: ${t}`);
  });
  page.on("pageerror", (e) => fail(`page error: ${e.message}`));
  page.on("requestfailed", (r) => fail(`failed to load ${r.url()}: ${r.failure()?.errorText}`));
  await page.goto(url, { waitUntil: "load" });
  return page;
}

// Pictures are decoded and measured by the browser itself, in a page of their own: each is
// kept there under a name, and only the numbers come back.
const analyser = await (await browser.newContext()).newPage();
async function picture(name, png) {
  return analyser.evaluate(async ([name, b64]) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const c = document.createElement("canvas");
    [c.width, c.height] = [img.naturalWidth, img.naturalHeight];
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    (window.pictures ||= {})[name] = g.getImageData(0, 0, c.width, c.height);
    return { width: c.width, height: c.height };
  }, [name, png.toString("base64")]);
}

// How much of a picture is the viridis heatmap: the lesser share of its pixels near the map's
// dark end and near its bright end, neither of which the window's greys come near.
async function heatmapShare(name) {
  return analyser.evaluate((name) => {
    const { data } = window.pictures[name];
    const ends = [[68, 1, 84], [253, 231, 37]];
    const near = [0, 0];
    for (let i = 0; i < data.length; i += 4) {
      ends.forEach(([r, g, b], k) => {
        if (Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 40) near[k]++;
      });
    }
    return Math.min(...near) / (data.length / 4);
  }, name);
}

// Parts of the window, as fractions of it: the heatmaps (right of the controls, above the
// bottom panel, left of the preview) and the preview's spheres.
const HEATMAPS = [0.23, 0.74, 0.04, 0.68];
const PREVIEW = [0.75, 0.96, 0.07, 0.78];

// The share of pixels that differ between two pictures of one size, in a part of the window.
async function changed(a, b, part = HEATMAPS) {
  return analyser.evaluate(([a, b, [x0, x1, y0, y1]]) => {
    const [p, q] = [window.pictures[a], window.pictures[b]];
    const [i0, i1] = [Math.floor(x0 * p.width), Math.floor(x1 * p.width)];
    const [j0, j1] = [Math.floor(y0 * p.height), Math.floor(y1 * p.height)];
    let differ = 0, n = 0;
    for (let j = j0; j < j1; j++) {
      for (let i = i0; i < i1; i++) {
        const k = 4 * (j * p.width + i);
        const d = Math.abs(p.data[k] - q.data[k]) + Math.abs(p.data[k + 1] - q.data[k + 1])
          + Math.abs(p.data[k + 2] - q.data[k + 2]);
        if (d > 24) differ++;
        n++;
      }
    }
    return differ / n;
  }, [a, b, part]);
}

// Drops a file on the page's canvas, as a user dragging it from their files does.
async function drop(page, file, type) {
  const b64 = (await readFile(file)).toString("base64");
  await page.evaluate(([name, b64, type]) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const data = new DataTransfer();
    data.items.add(new File([bytes], name, { type }));
    const canvas = document.getElementById("explorer");
    for (const kind of ["dragenter", "dragover", "drop"]) {
      canvas.dispatchEvent(new DragEvent(kind, { dataTransfer: data, bubbles: true, cancelable: true }));
    }
  }, [basename(file), b64, type]);
}

const fragment = (page) => decodeURIComponent(new URL(page.url()).hash.replace(/^#/, ""));
const params = (page) => Object.fromEntries(fragment(page).split("&").filter(Boolean).map((p) => p.split("=")));
const settle = (ms = 1500) => new Promise((ok) => setTimeout(ok, ms));

// Waits until the heatmap is on screen and keeps that picture as `name`; returns the seconds
// it took from t0.
async function firstHeatmap(page, name, t0, limit = 30) {
  for (;;) {
    await picture(name, await page.screenshot());
    if ((await heatmapShare(name)) > 0.02) return (Date.now() - t0) / 1000;
    if ((Date.now() - t0) / 1000 > limit) return Infinity;
    await settle(50);
  }
}

const report = {};
try {
  // 1. The first heatmap.
  const t0 = Date.now();
  const page = await open(origin + "/");
  report.first_heatmap_s = await firstHeatmap(page, "first", t0);
  if (!Number.isFinite(report.first_heatmap_s)) fail("no heatmap on screen within 30 s");
  await settle();
  await picture("before", await page.screenshot());
  const start = params(page);
  report.link_at_start = fragment(page);
  if (!start.alpha || !start.technique) fail(`the address bar holds no link to the view: '${page.url()}'`);

  // 2. A slider by the keyboard. Tab moves the focus widget by widget, one press a frame; the
  // right arrow moves a slider that has it (on anything else it moves the focus on instead).
  // So: a click on the empty end of the menu bar (no focus), k presses of Tab and the arrow,
  // for k = 1, 2, … until α or δ moves.
  let tabs = 0, moved = null;
  while (tabs < 40 && !moved) {
    tabs++;
    await page.mouse.click(viewport.width - 40, 12);
    await settle(100);
    for (let k = 0; k < tabs; k++) {
      await page.keyboard.press("Tab");
      await settle(60);
    }
    await page.keyboard.press("ArrowRight");
    await settle(400);
    const now = params(page);
    if (now.alpha !== start.alpha) moved = ["alpha", start.alpha, now.alpha];
    else if (now.delta !== start.delta) moved = ["delta", start.delta, now.delta];
  }
  report.slider = moved && `${moved[0]} ${moved[1]} → ${moved[2]} after ${tabs} Tab presses`;
  if (!moved) fail("no slider reached by Tab changed α or δ with the arrow keys");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await settle();
  await picture("after", await page.screenshot());
  report.heatmap_changed = await changed("before", "after");
  if (!(report.heatmap_changed > 0.001)) fail(`the slider did not change the heatmap (${report.heatmap_changed} of pixels)`);

  // 3. Export: Ctrl+E opens the window, Enter downloads the view.
  await page.keyboard.press("Escape");
  const wanted = page.waitForEvent("download", { timeout: 20000 });
  // The page keeps the browser's own Ctrl+E (the address bar's search) off the shortcut.
  await page.evaluate(() => window.addEventListener("keydown", (e) => {
    if (e.ctrlKey && e.key.toLowerCase() === "e") window.ctrlEKept = e.defaultPrevented;
  }, true));
  await settle(300);
  await picture("before export", await page.screenshot());
  await page.keyboard.press("Control+E");
  // Enter only once the export window is on screen: a slow frame (a busy machine, a throttled
  // headless tab) must not let the key arrive before the window that takes it.
  const asked = Date.now();
  for (;;) {
    await settle(100);
    await picture("export window", await page.screenshot());
    if ((await changed("before export", "export window", [0, 1, 0, 1])) > 0.005) break;
    if (Date.now() - asked > 15000) {
      fail("Ctrl+E showed no export window within 15 s");
      break;
    }
  }
  // The path box takes the keyboard on the frame after the window opens.
  await settle(300);
  if ((await page.evaluate(() => window.ctrlEKept)) !== true) fail("Ctrl+E reached the browser's own action");
  await page.keyboard.press("Enter");
  const download = await wanted.catch(() => null);
  if (!download) {
    fail("Ctrl+E then Enter gave no download");
  } else {
    const file = join(downloads, download.suggestedFilename());
    await download.saveAs(file);
    const bytes = await readFile(file);
    const signature = bytes.subarray(0, 8).equals(Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]));
    const decoded = signature ? await picture("download", bytes).catch(() => null) : null;
    report.download = { name: download.suggestedFilename(), bytes: bytes.length, size: decoded && `${decoded.width}x${decoded.height}` };
    if (!decoded) fail(`the download ${download.suggestedFilename()} is not a PNG that decodes`);
    else if (decoded.width !== 512 || decoded.height !== 512) fail(`the PNG is ${decoded.width}×${decoded.height}, not the grid's 512×512`);
  }
  await page.keyboard.press("Escape");

  // 4. Copy link, opened afresh: the same parameters and the same heatmap.
  await settle(500);
  await page.keyboard.press("Control+Shift+L");
  await settle(500);
  const copied = await page.evaluate(() => navigator.clipboard.readText()).catch((e) => `(unreadable: ${e})`);
  report.copied = copied;
  if (copied !== page.url()) fail(`Copy link gave '${copied}', not the page's link '${page.url()}'`);
  await picture("shared", await page.screenshot());
  const t1 = Date.now();
  const other = await open(copied.startsWith("http") ? copied : page.url());
  report.reopened_heatmap_s = await firstHeatmap(other, "reopened", t1);
  await settle();
  await picture("reopened", await other.screenshot());
  if (fragment(other) !== fragment(page)) fail(`the shared link reopened '${fragment(other)}', not '${fragment(page)}'`);
  report.shared_differs = await changed("shared", "reopened");
  if (!(report.shared_differs < 0.002)) fail(`the shared link's heatmap differs in ${report.shared_differs} of pixels`);

  // Settings persist in local storage (written every few seconds): the page opened again
  // without a link, in the same profile, comes back with the α the slider set.
  await settle(6000);
  const again = await open(origin + "/", page.context());
  await firstHeatmap(again, "again", Date.now());
  report.kept = params(again).alpha;
  if (report.kept !== params(page).alpha) fail(`settings were not kept: α ${report.kept}, not ${params(page).alpha}`);
  await again.close();

  // 5. Files dropped on the page: a normal map and a mesh change the preview, a technique file
  // the heatmap (it is selected).
  const root = fileURLToPath(new URL("../..", import.meta.url));
  const drops = [
    ["assets/rivets-normal.png", "image/png", PREVIEW],
    ["assets/rivets-sphere.glb", "model/gltf-binary", PREVIEW],
    ["techniques/cosine-power.toml", "application/toml", HEATMAPS],
  ];
  report.dropped = {};
  for (const [file, type, part] of drops) {
    await picture("undropped", await page.screenshot());
    await drop(page, join(root, file), type);
    await settle(3000);
    await picture("dropped", await page.screenshot());
    const share = await changed("undropped", "dropped", part);
    report.dropped[basename(file)] = share;
    if (!(share > 0.01)) fail(`dropping ${file} changed ${share} of the ${part === PREVIEW ? "preview" : "heatmaps"}`);
  }
  await page.screenshot({ path: screenshot.replace(/\.png$/, "") + "-dropped.png" });

  // The Figure 1 view from a link, for the screenshot.
  const figure = await open(origin + "/#view=figure-1&technique=chiang&alpha=0.05&delta=0.1");
  await firstHeatmap(figure, "figure", Date.now());
  await settle(2500);
  if (params(figure).view !== "figure-1") fail(`a Figure 1 link opened '${fragment(figure)}'`);
  await figure.screenshot({ path: screenshot });
  const wasm = (await readFile(join(site, "terminator-explorer_bg.wasm"))).length;
  report.wasm_mb = +(wasm / 1e6).toFixed(2);
  if (wasm >= 15e6) fail(`the wasm is ${wasm} bytes, not under 15 MB`);
  console.log(JSON.stringify(report));
} finally {
  await browser.close();
  server.close();
  await rm(downloads, { recursive: true, force: true });
}
if (problems.length > 0) {
  for (const p of problems) console.error(`check-web: ${p}`);
  process.exit(1);
}
