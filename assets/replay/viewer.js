// robofmu's replay page: a recorded run (the JSON payload in #robofmu-replay) drawn in 3D with
// three.js and urdf-loader, from the globals of vendor.js (THREE, OrbitControls, toCreasedNormals,
// URDFLoader).
// A classic script: the page is one file opened from file://, where module imports are refused.
(function () {
    'use strict';

    // The page's payload comes after this script: read it once the whole document is parsed.
    if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
    else main();

    function main() {
        const payload = JSON.parse(document.getElementById('robofmu-replay').textContent);
        const times = payload.time;
        const start = times[0];
        const end = times[times.length - 1];
        // |x~| per frame: the payload's, else the distance between the two paths.
        const tipErrors = payload.tip_error || (payload.tip_desired
            ? payload.tip_actual.map((p, i) => Math.hypot(...p.map((v, k) => v - payload.tip_desired[i][k])))
            : null);
        const NEAR_LIMIT = 0.02; // of the joint's range
        const COLOURS = {
            background: 0xf3f4f6,
            neutral: 0x9aa1ab,
            desired: 0x1b9e77,
            actual: 0x2266cc,
            nearLimit: 0xff8800,
            saturated: 0xe01010,
            skeleton: 0x59616d,
            axis: 0xc2185b,
        };
        // Joint colours in the plot and the joint list (Tableau 10).
        const SERIES = ['#4e79a7', '#f28e2b', '#e15759', '#76b7b2', '#59a14f', '#edc948', '#b07aa1',
            '#ff9da7', '#9c755f', '#bab0ac'];

        let resolveReady, rejectReady;
        const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });

        const api = {
            ready,
            duration: end - start,
            frames: times.length,
            time: () => state.time,
            setTime: t => { pause(); showTime(t); },
            play: () => play(),
            pause: () => pause(),
            setSpeed: s => setSpeed(s),
            tipWorld: () => tipWorld(),
            project: point => project(point),
        };
        window.robofmuReplay = api;

        const state = { time: start, playing: false, speed: 1, lastTick: 0, renderQueued: false };
        const messages = [...(payload.messages || [])];
        let view; // the scene, built by buildView

        // --- The run at time t -------------------------------------------------------------------

        // Frames are not evenly spaced in general (a run may record every Nth step): binary search.
        function frameAt(t) {
            let lo = 0, hi = times.length - 1;
            if (t <= times[0]) return { i: 0, alpha: 0 };
            if (t >= times[hi]) return { i: hi, alpha: 0 };
            while (hi - lo > 1) {
                const mid = (lo + hi) >> 1;
                if (times[mid] <= t) lo = mid; else hi = mid;
            }
            return { i: lo, alpha: (t - times[lo]) / (times[hi] - times[lo]) };
        }

        function interpolated(rows, { i, alpha }) {
            if (!rows) return null;
            const a = rows[i];
            if (alpha === 0) return a;
            const b = rows[i + 1];
            if (typeof a === 'number') return a + alpha * (b - a);
            return a.map((v, k) => v + alpha * (b[k] - v));
        }

        function sampleAt(t) {
            const frame = frameAt(t);
            return {
                q: interpolated(payload.q, frame),
                actual: interpolated(payload.tip_actual, frame),
                desired: interpolated(payload.tip_desired, frame),
                error: interpolated(tipErrors, frame),
                tau: interpolated(payload.tau, frame),
            };
        }

        function jointFlags(q, tau) {
            return payload.joints.map((joint, k) => {
                const range = joint.upper - joint.lower;
                const limited = joint.lower != null && joint.upper != null && range > 0;
                const margin = NEAR_LIMIT * range;
                // A saturated torque is tau_max, but in single precision in the payload: up to 6e-8
                // of it short.
                const tauMax = joint.tau_max;
                return {
                    nearLimit: limited && (q[k] - joint.lower <= margin || joint.upper - q[k] <= margin),
                    saturated: tau != null && tauMax != null && Math.abs(tau[k]) >= tauMax * (1 - 1e-6),
                };
            });
        }

        // --- Meshes from the payload ---------------------------------------------------------------

        function decodeBase64(text) {
            const binary = atob(text);
            const bytes = new Uint8Array(binary.length);
            for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
            return new DataView(bytes.buffer);
        }

        // DataView reads little-endian on any machine, as the payload is written.
        function float32s(text) {
            const data = decodeBase64(text);
            const values = new Float32Array(data.byteLength / 4);
            for (let i = 0; i < values.length; i++) values[i] = data.getFloat32(4 * i, true);
            return values;
        }

        function uint32s(text) {
            const data = decodeBase64(text);
            const values = new Uint32Array(data.byteLength / 4);
            for (let i = 0; i < values.length; i++) values[i] = data.getUint32(4 * i, true);
            return values;
        }

        // urdf-loader calls this for every <mesh>; `path` is the URDF's filename attribute unchanged,
        // thanks to the identity package resolver set in buildRobot.
        function loadMesh(path, manager, urdfMaterial, done) {
            const parts = payload.meshes && payload.meshes[path];
            if (!parts) {
                // robofmu already says which meshes it did not find.
                if (!messages.some(m => m.includes(path))) messages.push(`mesh not in this page, not drawn: ${path}`);
                done(null);
                return;
            }
            const group = new THREE.Group();
            for (const part of parts) {
                const welded = new THREE.BufferGeometry();
                welded.setAttribute('position', new THREE.BufferAttribute(float32s(part.positions), 3));
                welded.setIndex(new THREE.BufferAttribute(uint32s(part.indices), 1));
                // Parts come welded (shared vertices): normals averaged over every face at a vertex
                // would round off a machined edge, so faces meeting at more than 35 degrees keep theirs.
                const geometry = toCreasedNormals(welded, THREE.MathUtils.degToRad(35));
                let material = urdfMaterial;
                if (part.color) {
                    material = new THREE.MeshPhongMaterial({ name: 'mesh part colour' });
                    material.color.setRGB(part.color[0], part.color[1], part.color[2]);
                }
                group.add(new THREE.Mesh(geometry, material));
            }
            done(group);
        }

        // --- The robot -----------------------------------------------------------------------------

        // A 1x1 white GIF: what a URDF <texture> loads instead of its file, so that the page requests nothing.
        const WHITE_PIXEL = 'data:image/gif;base64,R0lGODlhAQABAIAAAP///wAAACwAAAAAAQABAAACAkQBADs=';

        function buildRobot() {
            const manager = new THREE.LoadingManager();
            manager.setURLModifier(url => {
                messages.push(`texture not in this page, not drawn: ${url}`);
                return WHITE_PIXEL;
            });
            const loader = new URDFLoader(manager);
            // Resolve `package://pkg/rest` back to itself, so that loadMesh sees the payload's keys.
            loader.packages = pkg => 'package://' + pkg;
            loader.workingPath = '';
            loader.loadMeshCb = loadMesh;
            const robot = loader.parse(payload.urdf);
            for (const joint of Object.values(robot.joints)) {
                // The page shows the run as it was, also past a limit.
                joint.ignoreLimits = true;
            }
            const base = robot.links[payload.base];
            const tip = robot.links[payload.tip];
            if (!base || !tip) throw new Error(`the URDF has no link ${base ? payload.tip : payload.base}`);

            // The scene's world frame is the chain's base link (the frame of the paths): place the
            // URDF root so that the base link sits at the origin. Joints above the base are at 0.
            robot.updateMatrixWorld(true);
            const rootFromBase = base.matrixWorld.clone().invert();
            rootFromBase.decompose(robot.position, robot.quaternion, robot.scale);
            robot.updateMatrixWorld(true);
            return { robot, base, tip };
        }

        // The meshes of a link itself, not those of the links below it.
        function ownMeshes(link) {
            const meshes = [];
            (function visit(object) {
                for (const child of object.children) {
                    if (child.isURDFJoint) continue;
                    if (child.isMesh) meshes.push(child);
                    visit(child);
                }
            })(link);
            return meshes;
        }

        // Every mesh gets its own material, so that tinting one link leaves the others alone.
        function prepareMaterials(robot) {
            robot.traverse(object => {
                if (!object.isMesh || !object.material.isMeshPhongMaterial) return;
                const material = object.material.clone();
                // urdf-loader's stand-in for a visual without <material> has no name: draw it grey.
                if (!material.name) material.color.setHex(COLOURS.neutral);
                // A texture is never in the page (WHITE_PIXEL): drawn until it loaded, it is black.
                material.map = null;
                object.material = material;
            });
        }

        function hasVisuals(robot) {
            let found = false;
            robot.traverse(object => { found = found || object.isURDFVisual; });
            return found;
        }

        // A robot without visuals, drawn as a kinematic diagram sized to the robot: a rod from each
        // link's origin to each of its child joints, a housing along every movable joint's axis (on the
        // link it moves, so that it takes that joint's tint) and an arrow showing the axis' sense.
        function addSkeleton(robot, size) {
            const radius = 0.016 * size;
            const material = () => new THREE.MeshPhongMaterial({ name: 'skeleton', color: COLOURS.skeleton });
            const up = new THREE.Vector3(0, 1, 0);
            for (const link of Object.values(robot.links)) {
                link.add(new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 12), material()));
                for (const joint of link.children.filter(c => c.isURDFJoint)) {
                    const offset = joint.position.clone();
                    const length = offset.length();
                    if (length < 1e-6) continue;
                    const rod = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length, 20), material());
                    rod.position.copy(offset).multiplyScalar(0.5);
                    rod.quaternion.setFromUnitVectors(up, offset.normalize());
                    link.add(rod);
                }
            }
            for (const joint of Object.values(robot.joints)) {
                if (joint.jointType === 'fixed') continue;
                const axis = joint.axis.clone().normalize();
                const housing = new THREE.Mesh(new THREE.CylinderGeometry(1.7 * radius, 1.7 * radius, 4 * radius, 28), material());
                housing.quaternion.setFromUnitVectors(up, axis);
                joint.children.find(c => c.isURDFLink).add(housing);
                const length = 7 * radius;
                joint.add(new THREE.ArrowHelper(axis, new THREE.Vector3(), length, COLOURS.axis, 0.3 * length, 0.2 * length));
            }
        }

        // The base frame's x, y, z as red, green, blue arrows (lines alone are one pixel thin).
        function baseAxes(size) {
            const axes = new THREE.Group();
            const length = 0.12 * size;
            [[1, 0, 0, 0xd62728], [0, 1, 0, 0x2ca02c], [0, 0, 1, 0x1f77b4]].forEach(([x, y, z, colour]) => {
                axes.add(new THREE.ArrowHelper(new THREE.Vector3(x, y, z), new THREE.Vector3(), length, colour, 0.2 * length, 0.1 * length));
            });
            return axes;
        }

        // The extent of the robot's kinematic tree: its link origins at the first frame.
        function treeBox(robot) {
            const box = new THREE.Box3();
            const point = new THREE.Vector3();
            for (const link of Object.values(robot.links)) box.expandByPoint(link.getWorldPosition(point));
            return box;
        }

        // --- The scene -----------------------------------------------------------------------------

        // The paths and the tip markers are drawn over the robot: the tip is often inside a hand.
        function onTop(object) {
            object.material.depthTest = false;
            object.renderOrder = 1;
            return object;
        }

        function pathLine(points, colour, dash) {
            const geometry = new THREE.BufferGeometry().setFromPoints(points.map(p => new THREE.Vector3(...p)));
            const material = dash
                ? new THREE.LineDashedMaterial({ color: colour, dashSize: dash, gapSize: 0.7 * dash })
                : new THREE.LineBasicMaterial({ color: colour });
            const line = new THREE.Line(geometry, material);
            if (dash) line.computeLineDistances();
            return onTop(line);
        }

        function marker(colour, radius) {
            return onTop(new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 10),
                new THREE.MeshBasicMaterial({ color: colour })));
        }

        // Grid lines every 0.1 m (or coarser for large robots) over about three times the reach.
        function groundGrid(size) {
            const cell = size > 4 ? 0.5 : 0.1;
            const divisions = Math.max(4, Math.ceil(3 * size / cell / 2) * 2);
            const grid = new THREE.GridHelper(divisions * cell, divisions, 0xb9bec6, 0xd9dce1);
            grid.rotation.x = Math.PI / 2; // three's grid lies in xz; the URDF's ground is xy
            return grid;
        }

        function addLights(scene) {
            scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.2));
            const sun = new THREE.DirectionalLight(0xffffff, 2.0);
            sun.position.set(2, -3, 5);
            scene.add(sun);
        }

        // A view from the front right and above, taking in the robot and both paths.
        function placeCamera(renderer, box, size) {
            const canvas = renderer.domElement;
            const camera = new THREE.PerspectiveCamera(40, canvas.clientWidth / canvas.clientHeight, 0.01 * size, 100 * size);
            camera.up.set(0, 0, 1); // URDF frames are z-up; set before OrbitControls reads it
            // Aim a little above the centre: the panels cover the top of the view.
            const target = box.getCenter(new THREE.Vector3()).add(new THREE.Vector3(0, 0, 0.08 * size));
            const distance = 0.5 * size / Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
            camera.position.copy(target).add(new THREE.Vector3(1.2, -1.6, 0.9).normalize().multiplyScalar(distance));
            const controls = new OrbitControls(camera, canvas);
            controls.target.copy(target);
            controls.update();
            controls.addEventListener('change', requestRender);
            return camera;
        }

        function buildView() {
            const container = document.getElementById('view');
            const renderer = new THREE.WebGLRenderer({ antialias: true });
            renderer.setPixelRatio(window.devicePixelRatio);
            renderer.setSize(container.clientWidth, container.clientHeight);
            container.appendChild(renderer.domElement);

            const scene = new THREE.Scene();
            scene.background = new THREE.Color(COLOURS.background);
            addLights(scene);
            const { robot, base, tip } = buildRobot();
            scene.add(robot);
            payload.joints.forEach((joint, k) => robot.setJointValue(joint.name, payload.q[0][k]));
            robot.updateMatrixWorld(true);

            const box = treeBox(robot);
            for (const p of [...payload.tip_actual, ...(payload.tip_desired || [])]) box.expandByPoint(new THREE.Vector3(...p));
            const visuals = hasVisuals(robot);
            if (visuals) box.union(new THREE.Box3().setFromObject(robot));
            const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.2);
            if (!visuals) addSkeleton(robot, size);
            prepareMaterials(robot);

            scene.add(groundGrid(size));
            scene.add(baseAxes(size));
            scene.add(pathLine(payload.tip_actual, COLOURS.actual, 0));
            const markers = { actual: marker(COLOURS.actual, 0.007 * size) };
            scene.add(markers.actual);
            if (payload.tip_desired) {
                scene.add(pathLine(payload.tip_desired, COLOURS.desired, 0.006 * size));
                markers.desired = marker(COLOURS.desired, 0.006 * size);
                scene.add(markers.desired);
            }
            const camera = placeCamera(renderer, box, size);

            // Per joint of q, the materials of the link it moves: what its tint colours.
            const jointMaterials = payload.joints.map(joint => {
                const urdfJoint = robot.joints[joint.name];
                if (!urdfJoint) throw new Error(`the URDF has no joint ${joint.name}`);
                const child = urdfJoint.children.find(c => c.isURDFLink);
                return ownMeshes(child).map(mesh => mesh.material).filter(m => m.emissive);
            });

            window.addEventListener('resize', () => {
                renderer.setSize(container.clientWidth, container.clientHeight);
                camera.aspect = container.clientWidth / container.clientHeight;
                camera.updateProjectionMatrix();
                plot.resize();
                render();
            });
            return { renderer, scene, camera, robot, base, tip, markers, jointMaterials };
        }

        function render() {
            view.renderer.render(view.scene, view.camera);
        }

        function requestRender() {
            if (state.renderQueued) return;
            state.renderQueued = true;
            requestAnimationFrame(() => { state.renderQueued = false; render(); });
        }

        function tint(materials, flags) {
            const colour = flags.saturated ? COLOURS.saturated : flags.nearLimit ? COLOURS.nearLimit : 0x000000;
            // Emission adds to the lit colour: at full strength the link would look flat.
            for (const material of materials) material.emissive.setHex(colour).multiplyScalar(0.6);
        }

        // --- Test hooks: positions from the scene graph --------------------------------------------

        function tipWorld() {
            view.robot.updateMatrixWorld(true);
            const baseFromWorld = view.base.matrixWorld.clone().invert();
            const tip = new THREE.Vector3().setFromMatrixPosition(view.tip.matrixWorld).applyMatrix4(baseFromWorld);
            return [tip.x, tip.y, tip.z];
        }

        function project(point) {
            view.robot.updateMatrixWorld(true);
            view.camera.updateMatrixWorld();
            const ndc = new THREE.Vector3(...point).applyMatrix4(view.base.matrixWorld).project(view.camera);
            const rect = view.renderer.domElement.getBoundingClientRect();
            return [rect.left + window.scrollX + (ndc.x + 1) / 2 * rect.width,
                rect.top + window.scrollY + (1 - ndc.y) / 2 * rect.height];
        }

        // --- The page around the view --------------------------------------------------------------

        const ui = {};

        function formatTime(t) {
            return t.toFixed(2);
        }

        function buildControls() {
            ui.play = document.getElementById('play');
            ui.scrubber = document.getElementById('scrubber');
            ui.time = document.getElementById('time');
            ui.speed = document.getElementById('speed');
            ui.error = document.getElementById('error');
            document.title = payload.title;
            document.getElementById('title').textContent = payload.title;
            ui.scrubber.min = start;
            ui.scrubber.max = end;
            ui.scrubber.step = 'any';
            document.getElementById('duration').textContent = formatTime(end);
            ui.play.addEventListener('click', () => (state.playing ? pause() : play()));
            ui.scrubber.addEventListener('input', () => { pause(); showTime(Number(ui.scrubber.value)); });
            ui.speed.addEventListener('change', () => setSpeed(Number(ui.speed.value)));
            window.addEventListener('keydown', event => {
                // Space on a focused control is that control's own key.
                if (event.code !== 'Space' || ['BUTTON', 'SELECT', 'SUMMARY'].includes(event.target.tagName)) return;
                event.preventDefault();
                state.playing ? pause() : play();
            });
            if (!payload.tip_desired) document.getElementById('legend-desired').hidden = true;
            if (!tipErrors) ui.error.parentElement.hidden = true;
        }

        function buildJointList() {
            const list = document.getElementById('joint-list');
            ui.joints = payload.joints.map((joint, k) => {
                const row = document.createElement('li');
                row.innerHTML = '<span class="swatch"></span><span class="name"></span>' +
                    '<span class="gauge"><span class="needle"></span></span><span class="value"></span>' +
                    '<span class="torque"></span>';
                row.querySelector('.swatch').style.background = SERIES[k % SERIES.length];
                row.querySelector('.name').textContent = joint.name;
                row.title = joint.name;
                list.appendChild(row);
                return {
                    row,
                    needle: row.querySelector('.needle'),
                    value: row.querySelector('.value'),
                    torque: row.querySelector('.torque'),
                };
            });
        }

        function showMessages() {
            if (messages.length === 0) return;
            const list = document.getElementById('message-list');
            for (const text of messages) {
                const item = document.createElement('li');
                item.textContent = text;
                list.appendChild(item);
            }
            document.getElementById('messages').hidden = false;
        }

        // Tracking errors run from micrometres to centimetres: each in a unit that shows its digits.
        function lengthUnit(metres) {
            const size = Math.abs(metres);
            if (size < 1e-4) return { name: 'µm', scale: 1e6, digits: 2 };
            if (size < 0.1) return { name: 'mm', scale: 1e3, digits: 3 };
            return { name: 'm', scale: 1, digits: 4 };
        }

        function formatLength(metres) {
            const unit = lengthUnit(metres);
            return `${(unit.scale * metres).toFixed(unit.digits)} ${unit.name}`;
        }

        function updatePage(sample) {
            ui.scrubber.value = state.time;
            ui.time.textContent = formatTime(state.time);
            ui.error.textContent = sample.error == null ? '–' : formatLength(sample.error);
            const flags = jointFlags(sample.q, sample.tau);
            payload.joints.forEach((joint, k) => {
                const entry = ui.joints[k];
                const revolute = view.robot.joints[joint.name].jointType !== 'prismatic';
                entry.value.textContent = revolute
                    ? `${THREE.MathUtils.radToDeg(sample.q[k]).toFixed(1)}°`
                    : formatLength(sample.q[k]);
                entry.torque.textContent = sample.tau ? `${sample.tau[k].toFixed(1)} ${revolute ? 'N·m' : 'N'}` : '';
                const range = joint.upper - joint.lower;
                entry.needle.style.left = range > 0
                    ? `${100 * Math.min(1, Math.max(0, (sample.q[k] - joint.lower) / range))}%`
                    : '50%';
                entry.row.classList.toggle('near-limit', flags[k].nearLimit);
                entry.row.classList.toggle('saturated', flags[k].saturated);
                tint(view.jointMaterials[k], flags[k]);
            });
            plot.draw(state.time);
        }

        // --- Time ----------------------------------------------------------------------------------

        function showTime(t) {
            state.time = Math.min(end, Math.max(start, Number(t)));
            const sample = sampleAt(state.time);
            payload.joints.forEach((joint, k) => view.robot.setJointValue(joint.name, sample.q[k]));
            view.markers.actual.position.set(...sample.actual);
            if (view.markers.desired) view.markers.desired.position.set(...sample.desired);
            updatePage(sample);
            render();
        }

        function tick(now) {
            if (!state.playing) return;
            // A frame's timestamp is when the frame began: it may precede the play() that asked for it.
            const elapsed = Math.max(0, now - state.lastTick) / 1000;
            state.lastTick = now;
            showTime(state.time + state.speed * elapsed);
            if (state.time >= end) pause();
            else requestAnimationFrame(tick);
        }

        function play() {
            if (state.playing) return;
            if (state.time >= end) showTime(start);
            state.playing = true;
            state.lastTick = performance.now();
            ui.play.textContent = '❚❚';
            ui.play.title = 'Pause (space)';
            requestAnimationFrame(tick);
        }

        function pause() {
            state.playing = false;
            ui.play.textContent = '▶';
            ui.play.title = 'Play (space)';
        }

        function setSpeed(speed) {
            state.speed = Math.min(10, Math.max(0.1, Number(speed)));
            const option = [...ui.speed.options].find(o => Number(o.value) === state.speed);
            if (option) ui.speed.value = option.value;
        }

        // --- The plot: |x~| and the torques against time, a cursor at the current time ------------

        const plot = (function () {
            const canvas = document.getElementById('plot');
            const panel = document.getElementById('plot-panel');
            const context = canvas.getContext('2d');
            const torques = payload.tau;
            // Torques against their limits when every joint has one: the +-1 lines are then every
            // joint's +-tau_max, and a wrist's saturation shows as plainly as a shoulder's.
            const normalised = torques && payload.joints.every(j => j.tau_max);
            const charts = [];
            if (tipErrors) {
                const unit = lengthUnit(tipErrors.reduce((a, b) => Math.max(a, b), 0));
                charts.push({ label: `|x̃| (${unit.name})`, series: [tipErrors.map(e => unit.scale * e)], colours: [SERIES[0]], floor: 0 });
            }
            if (torques) {
                const columns = payload.joints.map((joint, k) =>
                    torques.map(row => (normalised ? row[k] / joint.tau_max : row[k])));
                const limits = normalised ? [1] : [...new Set(payload.joints.map(j => j.tau_max).filter(Boolean))];
                charts.push({
                    label: normalised ? 'τ / τmax' : 'τ (N·m, N)',
                    series: columns,
                    colours: columns.map((_, k) => SERIES[k % SERIES.length]),
                    limits,
                });
            }
            if (charts.length === 0) {
                panel.hidden = true;
                return { draw() {}, resize() {} };
            }
            const margin = { left: 44, right: 10, top: 20, bottom: 20, gap: 30 };
            let background = null; // the curves, drawn once per size; the cursor goes on top
            let width = 0, height = 0;

            function chartBox(index) {
                const h = (height - margin.top - margin.bottom - margin.gap * (charts.length - 1)) / charts.length;
                return { x: margin.left, y: margin.top + index * (h + margin.gap), w: width - margin.left - margin.right, h };
            }

            function xOf(t, box) {
                return box.x + (end > start ? (t - start) / (end - start) : 0) * box.w;
            }

            function drawChart(chart, box) {
                let lo = chart.floor ?? Infinity, hi = -Infinity;
                for (const column of chart.series) for (const v of column) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
                for (const limit of chart.limits || []) { lo = Math.min(lo, -limit); hi = Math.max(hi, limit); }
                if (!(hi > lo)) hi = lo + 1;
                const pad = 0.06 * (hi - lo);
                lo = chart.floor === 0 ? 0 : lo - pad;
                hi += pad;
                const yOf = v => box.y + box.h - (v - lo) / (hi - lo) * box.h;

                context.strokeStyle = '#d0d4da';
                context.lineWidth = 1;
                context.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
                context.fillStyle = '#555c66';
                context.font = '11px system-ui, sans-serif';
                context.textAlign = 'right';
                context.textBaseline = 'middle';
                for (const v of [lo, hi]) context.fillText(v.toPrecision(3), box.x - 4, yOf(v));
                context.textAlign = 'left';
                context.textBaseline = 'bottom';
                context.fillText(chart.label, box.x, box.y - 3);

                context.save();
                context.beginPath();
                context.rect(box.x, box.y, box.w, box.h);
                context.clip();
                context.setLineDash([5, 4]);
                context.strokeStyle = '#e01010';
                for (const limit of chart.limits || []) {
                    for (const v of [-limit, limit]) {
                        context.beginPath();
                        context.moveTo(box.x, yOf(v));
                        context.lineTo(box.x + box.w, yOf(v));
                        context.stroke();
                    }
                }
                context.setLineDash([]);
                chart.series.forEach((column, k) => {
                    context.strokeStyle = chart.colours[k];
                    context.beginPath();
                    column.forEach((v, i) => {
                        const x = xOf(times[i], box), y = yOf(v);
                        if (i === 0) context.moveTo(x, y); else context.lineTo(x, y);
                    });
                    context.stroke();
                });
                context.restore();
            }

            function resize() {
                const ratio = window.devicePixelRatio || 1;
                width = canvas.clientWidth;
                height = canvas.clientHeight;
                canvas.width = Math.round(width * ratio);
                canvas.height = Math.round(height * ratio);
                context.setTransform(ratio, 0, 0, ratio, 0, 0);
                context.clearRect(0, 0, width, height);
                charts.forEach((chart, index) => drawChart(chart, chartBox(index)));
                const last = chartBox(charts.length - 1);
                context.fillStyle = '#555c66';
                context.textBaseline = 'top';
                context.textAlign = 'left';
                context.fillText(`${formatTime(start)} s`, last.x, last.y + last.h + 4);
                context.textAlign = 'right';
                context.fillText(`${formatTime(end)} s`, last.x + last.w, last.y + last.h + 4);
                background = context.getImageData(0, 0, canvas.width, canvas.height);
            }

            function draw(t) {
                if (!background) resize();
                context.putImageData(background, 0, 0);
                const first = chartBox(0), last = chartBox(charts.length - 1);
                const x = Math.round(xOf(t, first)) + 0.5;
                context.strokeStyle = '#20242a';
                context.lineWidth = 1;
                context.beginPath();
                context.moveTo(x, first.y);
                context.lineTo(x, last.y + last.h);
                context.stroke();
            }

            // A click (or a drag) on the plot seeks the run to the time under the pointer.
            function seek(event) {
                const box = chartBox(0);
                const rect = canvas.getBoundingClientRect();
                const fraction = (event.clientX - rect.left - box.x) / box.w;
                api.setTime(start + Math.min(1, Math.max(0, fraction)) * (end - start));
            }
            canvas.addEventListener('pointerdown', event => { canvas.setPointerCapture(event.pointerId); seek(event); });
            canvas.addEventListener('pointermove', event => { if (canvas.hasPointerCapture(event.pointerId)) seek(event); });
            return { draw, resize };
        })();

        // --- Start ---------------------------------------------------------------------------------

        try {
            buildControls();
            buildJointList();
            view = buildView();
            showMessages();
            showTime(start);
            resolveReady();
        } catch (error) {
            document.getElementById('failure').textContent = `This replay could not be drawn: ${error.message}`;
            document.getElementById('failure').hidden = false;
            rejectReady(error);
            throw error;
        }
    }
})();
