// Opens a replay page in headless Chromium (WebGL through SwiftShader) and prints what a test
// needs to judge it, as one JSON object on stdout:
//   node tests/replay/check.mjs PAGE.html SHOT_START.png SHOT_MIDDLE.png [POINTS_JSON]
// POINTS_JSON: [[x, y, z], ...] in the robot's base frame, projected at both times.
// Printed: console errors and page errors, every network request (none is expected), the page's
// messages, duration and frames, the rectangles of its panels, at t = start and t = start + duration/2 the
// screenshot, tipWorld(), its projection and the points' projections, and the time the scrubber,
// a click on the plot and playback moved to.
import { mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const [pagePath, startShot, middleShot, pointsJson = '[]'] = process.argv.slice(2);
if (!middleShot) {
    console.error('usage: node check.mjs PAGE.html SHOT_START.png SHOT_MIDDLE.png [POINTS_JSON]');
    process.exit(2);
}
const points = JSON.parse(pointsJson);

// playwright-core is installed (pinned) with the page's libraries in assets/replay.
const assets = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..', 'assets', 'replay');
const { chromium } = createRequire(join(assets, 'package.json'))('playwright-core');

// SwiftShader gives WebGL without a GPU or a display; the rest keeps Chromium from calling home.
const CHROMIUM_ARGS = [
    '--headless', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
    '--disable-sync',
];

const profile = mkdtempSync(join(tmpdir(), 'robofmu-replay-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
});
const report = { console_errors: [], page_errors: [], requests: [] };
try {
    const page = context.pages()[0] || await context.newPage();
    const url = pathToFileURL(resolve(pagePath)).href;
    page.on('console', message => {
        if (message.type() === 'error') report.console_errors.push(message.text());
    });
    page.on('pageerror', error => report.page_errors.push(String(error)));
    page.on('request', request => {
        const target = request.url();
        if (target !== url && !target.startsWith('data:') && !target.startsWith('blob:')) report.requests.push(target);
    });
    await page.goto(url);
    await page.evaluate(() => window.robofmuReplay.ready);
    Object.assign(report, await page.evaluate(() => {
        const rects = {};
        for (const element of document.querySelectorAll('.panel, #bar')) {
            if (element.hidden) continue;
            const r = element.getBoundingClientRect();
            rects[element.id] = [r.left, r.top, r.right, r.bottom];
        }
        return {
            messages: [...document.querySelectorAll('#message-list li')].map(item => item.textContent),
            duration: robofmuReplay.duration,
            frames: robofmuReplay.frames,
            viewport: [window.innerWidth, window.innerHeight],
            panels: rects,
        };
    }));
    const start = await page.evaluate(() => robofmuReplay.time());
    report.at = [];
    for (const [t, shot] of [[start, startShot], [start + report.duration / 2, middleShot]]) {
        const seen = await page.evaluate(([t, points]) => {
            robofmuReplay.setTime(t);
            const tip = robofmuReplay.tipWorld();
            return {
                time: robofmuReplay.time(),
                joints: [...document.querySelectorAll('#joint-list li')].map(row => ({
                    near_limit: row.classList.contains('near-limit'),
                    saturated: row.classList.contains('saturated'),
                })),
                tip_world: tip,
                tip_projected: robofmuReplay.project(tip),
                projected: points.map(p => robofmuReplay.project(p)),
            };
        }, [t, points]);
        await page.screenshot({ path: shot });
        report.at.push({ ...seen, screenshot: shot });
    }

    // As a user drags it: the range input's value changes, then it fires `input`.
    const target = start + 0.25 * report.duration;
    report.scrubber = await page.evaluate(target => {
        const scrubber = document.getElementById('scrubber');
        scrubber.value = String(target);
        scrubber.dispatchEvent(new Event('input', { bubbles: true }));
        return { set_to: Number(scrubber.value), time: robofmuReplay.time() };
    }, target);

    // A click in the middle of the plot seeks to about the middle of the run.
    const plot = await page.locator('#plot').boundingBox();
    await page.mouse.click(plot.x + plot.width / 2, plot.y + plot.height / 2);
    report.plot_click = { time: await page.evaluate(() => robofmuReplay.time()) };

    // Half a second of playback at 2x should move the time about one second on.
    report.playback = await page.evaluate(async () => {
        const from = robofmuReplay.time();
        robofmuReplay.setSpeed(2);
        robofmuReplay.play();
        const wallStart = performance.now();
        await new Promise(done => setTimeout(done, 500));
        robofmuReplay.pause();
        return { from, to: robofmuReplay.time(), wall_s: (performance.now() - wallStart) / 1000, speed: 2 };
    });
} finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify(report) + '\n');
