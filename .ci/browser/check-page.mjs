// Opens a page in Debian's headless Chromium (driven by Playwright) and fails unless it loads
// cleanly: every image decoded, every MathML equation laid out, no console error, page error
// or failed request, and (with a PDF path) it prints to at least MIN_PAGES pages.
// Writes a screenshot of the whole page and, if asked, the printed PDF.
//
// Usage: node check-page.mjs PAGE.html SCREENSHOT.png [PRINTED.pdf MIN_PAGES]
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";
import { writeFileSync } from "node:fs";
import { resolve } from "node:path";

const [page_path, screenshot, pdf, min_pages] = process.argv.slice(2);
if (!page_path || !screenshot) {
  console.error("usage: node check-page.mjs PAGE.html SCREENSHOT.png [PRINTED.pdf MIN_PAGES]");
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
// The flags this machine's closed network needs (no background connections); Playwright
// gives it a fresh profile of its own.
const browser = await chromium.launch({
  executablePath,
  args: [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
  ],
});
const problems = [];
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`failed to load ${r.url()}: ${r.failure()?.errorText}`));
  await page.goto(pathToFileURL(resolve(page_path)).href, { waitUntil: "load" });
  const report = await page.evaluate(() => {
    const images = [...document.images].map((img) => ({
      src: img.getAttribute("src"),
      ok: img.complete && img.naturalWidth > 0,
      width: img.naturalWidth,
    }));
    const math = [...document.querySelectorAll("math")].map((m) => {
      const r = m.getBoundingClientRect();
      return { width: r.width, height: r.height };
    });
    const sections = document.querySelectorAll("section").length;
    return { images, math, sections, title: document.title };
  });
  for (const img of report.images) {
    if (!img.ok) problems.push(`image did not load: ${img.src}`);
  }
  if (report.images.length === 0) problems.push("the page has no images");
  report.math.forEach((m, k) => {
    if (!(m.width > 20 && m.height > 10)) problems.push(`equation ${k + 1} was not laid out (${m.width}×${m.height})`);
  });
  await page.screenshot({ path: screenshot, fullPage: true });
  let pages = null;
  if (pdf) {
    const bytes = await page.pdf({ format: "A4", printBackground: true });
    writeFileSync(pdf, bytes);
    pages = (bytes.toString("latin1").match(/\/Type\s*\/Page[^s]/g) || []).length;
    const least = Number(min_pages || 1);
    if (pages < least) problems.push(`printed to ${pages} pages, fewer than the ${least} topics`);
  }
  console.log(JSON.stringify({
    title: report.title,
    images: report.images.length,
    equations: report.math.length,
    sections: report.sections,
    printed_pages: pages,
  }));
} finally {
  await browser.close();
}
if (problems.length > 0) {
  for (const p of problems) console.error(`check-page: ${p}`);
  process.exit(1);
}
