// coopsim viewer: draws a planned multi-robot task from the JSON embedded in the page.
//
// Data format: see coopsim.viz.data.viewer_data (Python). Poses are flat rows of a 3x4
// matrix [R | p] (12 numbers), positions in metres, the reference frame is z-up.
// Every name or text that comes from a task file goes into the DOM with textContent.
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  Float32BufferAttribute,
  GridHelper,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  PlaneGeometry,
  Quaternion,
  Scene,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const RED = "#e0162b";
const OBJECT_COLOR = "#c9a063";
const PHASE_COLORS = ["#9aa5b1", "#5b8def", "#2fb380", "#e6a23c", "#b07cd8", "#7f8c8d"];
const Y_AXIS = new Vector3(0, 1, 0);
const MARK_COLOR = "#3b2a14";               // orientation marks on the object
const CLOSEST_COLOR = "#c2008a";            // the closest pair's line and label
const AXIS_COLORS = ["#d7301f", "#1a9850", "#2b59c3"];
// camera presets: direction from the target to the camera (z up)
const PRESETS = {
  front: { dir: [-1, 0, 0], tip: "looking along +x" },
  side: { dir: [0, -1, 0], tip: "looking along +y" },
  top: { dir: [0, -1e-3, 1], tip: "looking down -z (+y up the picture)" },
  iso: { dir: [-1, -1, 0.8], tip: "isometric, from -x -y above" },
};

// ---------------------------------------------------------------------------------------
// small DOM helpers (text only, never innerHTML)
function el(tag, attrs = {}, text = null) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k === "style") e.style.cssText = v;
    else e.setAttribute(k, v);
  }
  if (text !== null) e.textContent = String(text);
  return e;
}

function poseMatrix(a, o, out = new Matrix4()) {
  // a: flat array of 3x4 rows [R | p]; o: offset of the pose in a
  out.set(a[o], a[o + 1], a[o + 2], a[o + 3],
    a[o + 4], a[o + 5], a[o + 6], a[o + 7],
    a[o + 8], a[o + 9], a[o + 10], a[o + 11],
    0, 0, 0, 1);
  return out;
}

// a triangle mesh from the viewer data: flat vertices (m) and flat face indices
function meshGeometry(m) {
  const indexed = new BufferGeometry();
  indexed.setAttribute("position", new Float32BufferAttribute(m.vertices, 3));
  indexed.setIndex(m.faces);
  const g = indexed.toNonIndexed();       // one normal per face: flat faces, sharp edges
  g.computeVertexNormals();
  return g;
}

// the bytes of a base64 string, in a fresh (aligned) buffer
function b64Buffer(text) {
  const bin = atob(text);
  const u = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
  return u.buffer;
}

// a robot link's visual mesh: base64 uint16 vertices quantised in the mesh's box
// (lo + value * step, m) and uint16/uint32 indices
function packedGeometry(m) {
  const g = new BufferGeometry();
  const qv = new Uint16Array(b64Buffer(m.vertices));
  const pos = new Float32Array(qv.length);
  for (let i = 0; i < qv.length; i++) pos[i] = m.lo[i % 3] + qv[i] * m.step[i % 3];
  g.setAttribute("position", new BufferAttribute(pos, 3));
  const idx = m.index_bytes === 2 ? new Uint16Array(b64Buffer(m.faces))
    : new Uint32Array(b64Buffer(m.faces));
  g.setIndex(new BufferAttribute(idx, 1));
  g.computeVertexNormals();
  return g;
}

// a text label that always faces the camera (a sprite with a canvas texture)
function textSprite(text, color, height) {
  const c = document.createElement("canvas");
  const px = 64;
  const g = c.getContext("2d");
  g.font = `bold ${px}px system-ui, sans-serif`;
  const w = Math.ceil(g.measureText(text).width) + 16;
  c.width = w;
  c.height = px + 16;
  g.font = `bold ${px}px system-ui, sans-serif`;
  g.textAlign = "center";
  g.textBaseline = "middle";
  g.lineWidth = 10;
  g.strokeStyle = "rgba(255,255,255,0.9)";
  g.strokeText(text, w / 2, c.height / 2);
  g.fillStyle = color;
  g.fillText(text, w / 2, c.height / 2);
  const tex = new CanvasTexture(c);
  tex.colorSpace = SRGBColorSpace;
  const s = new Sprite(new SpriteMaterial({ map: tex, depthTest: false, transparent: true }));
  s.scale.set((height * w) / c.height, height, 1);
  s.renderOrder = 10;
  s.userData.text = text;
  return s;
}

// x, y, z axes as shaded arrows (radius a few % of their length), optionally labelled
function labelledAxes(len, labels, suffix = "") {
  const group = new Group();
  const r = len * 0.025;
  const shaft = new CylinderGeometry(r, r, len * 0.82, 12, 1);
  const tip = new ConeGeometry(r * 2.4, len * 0.18, 16, 1);
  const dirs = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)];
  group.userData.labels = [];
  dirs.forEach((dir, k) => {
    const mat = new MeshStandardMaterial({ color: AXIS_COLORS[k], roughness: 0.5 });
    const q = new Quaternion().setFromUnitVectors(Y_AXIS, dir);
    const a = new Mesh(shaft, mat);
    a.quaternion.copy(q);
    a.position.copy(dir).multiplyScalar(len * 0.41);
    const b = new Mesh(tip, mat);
    b.quaternion.copy(q);
    b.position.copy(dir).multiplyScalar(len * 0.91);
    group.add(a, b);
    if (labels) {
      const s = textSprite("xyz"[k] + suffix, AXIS_COLORS[k], len * 0.2);
      s.position.copy(dir).multiplyScalar(len * 1.14);
      group.add(s);
      group.userData.labels.push(s);
    }
  });
  return group;
}

function fmt(v, digits) {
  return Number.isFinite(v) ? v.toFixed(digits) : "-";
}

// ---------------------------------------------------------------------------------------
class Viewer {
  constructor(data, root) {
    this.data = data;
    this.root = root;
    this.M = data.t.length;
    this.frame = 0;
    this.playing = false;
    this.speed = 1.0;
    this.playTime = data.t[0];
    this.lastTick = null;
    this.renderQueued = false;
    this.lengthFactor = data.units.length_factor;
    this.lengthUnit = data.units.length;
    this.tmpM = new Matrix4();
    this.tmpA = new Vector3();
    this.tmpB = new Vector3();
    this.tmpQ = new Quaternion();

    this.buildDom();
    this.buildScene();
    this.buildRobots();
    this.buildObject();
    this.buildClosest();
    this.buildTimelineStrip();
    this.setPreset("front");
  }


  // --- DOM ------------------------------------------------------------------------------
  buildDom() {
    const d = this.data;
    const root = this.root;
    this.view = el("div", { id: "view" });
    root.appendChild(this.view);

    const hud = el("div", { id: "hud", class: "panel" });
    hud.appendChild(el("div", { id: "title", class: "title" }, d.title));
    const sub = [d.task ? `task: ${d.task}` : null, d.workcell ? `workcell: ${d.workcell}` : null]
      .filter(Boolean).join("  ·  ");
    if (sub) hud.appendChild(el("div", { class: "sub" }, sub));
    this.hudTime = el("div", { id: "hud-time", class: "big" });
    this.hudPhase = el("div", { id: "hud-phase" });
    this.hudObject = el("div", { id: "hud-object", class: "mono" });
    this.hudStatus = el("div", { id: "hud-status" });
    hud.append(this.hudTime, this.hudPhase, this.hudObject, this.hudStatus);
    hud.appendChild(el("div", { id: "hud-samples", class: "sub" },
      `showing ${d.n_shown} of ${d.n_samples} samples (at most ${d.max_rate} samples/s)` +
      ` · lengths in ${this.lengthUnit}`));
    root.appendChild(hud);

    const legend = el("div", { id: "legend", class: "panel" });
    legend.appendChild(el("div", { class: "head" }, "Robots"));
    d.robots.forEach((r, i) => {
      const row = el("div", { class: "legend-row", "data-robot": String(i) });
      row.appendChild(el("span", { class: "swatch", style: `background:${r.color}` }));
      row.appendChild(el("span", { class: "robot-name" }, r.name));
      legend.appendChild(row);
    });
    const objRow = el("div", { class: "legend-row" });
    objRow.appendChild(el("span", { class: "swatch", style: `background:${OBJECT_COLOR}` }));
    objRow.appendChild(el("span", {}, `${d.object.name || "object"} (${d.object.shape})`));
    legend.appendChild(objRow);
    const badRow = el("div", { class: "legend-row" });
    badRow.appendChild(el("span", { class: "swatch", style: `background:${RED}` }));
    badRow.appendChild(el("span", {}, "in 3D: flagged link / robot"));
    legend.appendChild(badRow);
    // the kinds of violation the timeline lanes show, those that occur in this plan
    legend.appendChild(el("div", { class: "head" }, "Timeline"));
    const present = d.status_bits.filter((s) => d.robots.some((r) => r.status.some((b) => b & s.bit)));
    for (const s of present) {
      const row = el("div", { class: "legend-row kind-row", "data-kind": s.name });
      row.appendChild(el("span", { class: "swatch", style: `background:${s.color}` }));
      row.appendChild(el("span", {}, s.name.toLowerCase().replace(/_/g, " ")));
      legend.appendChild(row);
    }
    // the object's own collisions (its lane), by what it touches
    const ol = d.object_lane;
    const objKinds = ol ? ol.kinds.filter((k) => ol.bits.some((b) => b & k.bit)) : [];
    for (const k of objKinds) {
      const row = el("div", { class: "legend-row kind-row", "data-kind": `object-${k.name}` });
      row.appendChild(el("span", { class: "swatch", style: `background:${k.color}` }));
      row.appendChild(el("span", {}, `object – ${k.name}` +
        (ol.first[k.name] !== undefined ? ` (from ${fmt(ol.first[k.name], 2)} s)` : "")));
      legend.appendChild(row);
    }
    if (!present.length && !objKinds.length) {
      legend.appendChild(el("div", { class: "legend-row sub" }, "no violation"));
    }
    if (d.interference) {
      const row = el("div", { class: "legend-row kind-row", "data-kind": "clearance" });
      row.appendChild(el("span", { class: "swatch", style: `background:${CLOSEST_COLOR}` }));
      row.appendChild(el("span", {}, "closest pair / clearance"));
      legend.appendChild(row);
    }

    legend.appendChild(el("div", { class: "head" }, "Show"));
    this.toggles = {};
    for (const [key, label, on] of [["refFrame", "reference frame", true],
      ["baseFrames", "base frames", false], ["objectFrame", "object frame", true],
      ["toolFrames", "tool frames", false], ["paths", "tool paths", true],
      ["closest", "closest pair", true], ["grid", "floor grid", true]]) {
      const lab = el("label", { class: "toggle" });
      const box = el("input", { type: "checkbox", id: `show-${key}` });
      box.checked = on;
      box.addEventListener("change", () => { this.applyToggles(); this.requestRender(); });
      lab.append(box, document.createTextNode(" " + label));
      legend.appendChild(lab);
      this.toggles[key] = box;
    }
    root.appendChild(legend);

    const bar = el("div", { id: "controls", class: "panel" });
    this.playBtn = el("button", { id: "play", title: "play / pause (space)" }, "▶ play");
    this.playBtn.addEventListener("click", () => this.togglePlay());
    const speedSel = el("select", { id: "speed", title: "playback speed" });
    for (const s of [0.1, 0.25, 0.5, 1, 2, 4]) {
      const o = el("option", { value: String(s) }, `${s}×`);
      if (s === 1) o.selected = true;
      speedSel.appendChild(o);
    }
    speedSel.addEventListener("change", () => { this.speed = Number(speedSel.value); });
    const tl = el("div", { id: "timeline" });
    this.slider = el("input", { id: "slider", type: "range", min: "0",
      max: String(this.M - 1), step: "1", value: "0" });
    this.slider.addEventListener("input", () => {
      this.pause();
      this.setFrame(Number(this.slider.value));
    });
    const sliderRow = el("div", { class: "lane-row" });
    sliderRow.append(el("span", { class: "lane-label" }, ""), this.slider);
    tl.append(sliderRow);
    this.buildLanesDom(tl);
    const cams = el("div", { id: "cams" });
    for (const [p, spec] of Object.entries(PRESETS)) {
      const b = el("button", { "data-preset": p, title: spec.tip }, p);
      b.addEventListener("click", () => this.setPreset(p));
      cams.appendChild(b);
    }
    bar.append(this.playBtn, speedSel, tl, cams);
    root.appendChild(bar);
    this.controlsPanel = bar;
    this.closestLabel = el("div", { id: "closest-label" });
    root.appendChild(this.closestLabel);

    window.addEventListener("keydown", (ev) => {
      if (ev.target && ev.target.tagName === "INPUT" && ev.target.type !== "range") return;
      if (ev.code === "Space") { ev.preventDefault(); this.togglePlay(); }
      else if (ev.code === "ArrowRight") { this.pause(); this.setFrame(this.frame + 1); }
      else if (ev.code === "ArrowLeft") { this.pause(); this.setFrame(this.frame - 1); }
    });
  }

  // the timeline under the slider: phase names, one lane per robot (its violations by
  // kind), one for the cell (the smallest clearance, red where below the threshold)
  buildLanesDom(tl) {
    const d = this.data;
    const M = this.M;
    const pct = (i) => (M > 1 ? (100 * i) / (M - 1) : 0);
    const phaseRow = el("div", { class: "lane-row", id: "phase-lane" });
    const track = el("div", { class: "phase-track" });
    let a = 0;
    for (let i = 1; i <= M; i++) {
      if (i < M && d.phase[i] === d.phase[a]) continue;
      // a run of one phase from sample a to sample i - 1 (its bar reaches the next one)
      const name = d.phases[d.phase[a]];
      const label = d.phase_labels[name] || name;
      const left = pct(a);
      const right = i < M ? pct(i) : 100;
      const seg = el("div", { class: "phase-seg", "data-phase": name,
        title: `${label}: t = ${fmt(d.t[a], 2)} to ${fmt(d.t[Math.min(i, M - 1)], 2)} s`,
        style: `left:${left}%;width:${Math.max(right - left, 0.2)}%;` +
          `background:${PHASE_COLORS[d.phase[a] % PHASE_COLORS.length]}` }, label);
      track.appendChild(seg);
      a = i;
    }
    phaseRow.append(el("span", { class: "lane-label" }, "phase"), track);
    tl.appendChild(phaseRow);
    this.lanes = [];
    d.robots.forEach((r, k) => {
      const row = el("div", { class: "lane-row robot-lane", "data-robot": String(k) });
      const lab = el("span", { class: "lane-label", title: r.name });
      lab.appendChild(el("span", { class: "swatch small", style: `background:${r.color}` }));
      lab.appendChild(el("span", { class: "lane-name" }, r.name));
      const c = el("canvas", { class: "lane", height: "10" });
      row.append(lab, c);
      tl.appendChild(row);
      this.lanes.push({ canvas: c, robot: r });
    });
    if (d.object_lane) {
      // the object's lane: its collisions with the floor, obstacles and robots by kind
      const row = el("div", { class: "lane-row", id: "object-lane" });
      const name = d.object.name || "object";
      const lab = el("span", { class: "lane-label",
        title: `${name}: in collision with the floor, an obstacle or a robot` });
      lab.appendChild(el("span", { class: "swatch small", style: `background:${OBJECT_COLOR}` }));
      lab.appendChild(el("span", { class: "lane-name" }, name));
      const c = el("canvas", { class: "lane", height: "10" });
      row.append(lab, c);
      tl.appendChild(row);
      this.objectLane = c;
    }
    if (d.interference) {
      const row = el("div", { class: "lane-row", id: "cell-lane" });
      const c = el("canvas", { class: "lane", height: "14" });
      row.append(el("span", { class: "lane-label", title: "the smallest distance between any two bodies" },
        "clearance"), c);
      tl.appendChild(row);
      this.cellLane = c;
    }
    this.cursor = el("div", { id: "cursor" });
    tl.appendChild(this.cursor);
  }

  buildTimelineStrip() {
    const d = this.data;
    const M = this.M;
    // a lane's canvas sized to its box and cleared; x(i), dx: sample i's place and width
    const laneCanvas = (c) => {
      const w = Math.max(50, c.clientWidth || 600);
      const h = c.height;
      c.width = w;
      const g = c.getContext("2d");
      g.fillStyle = "#e6e9ee";
      g.fillRect(0, 0, w, h);
      const x = (i) => (M > 1 ? (i / (M - 1)) * (w - 1) : 0);
      const dx = M > 1 ? Math.max(1, w / (M - 1)) : w;
      return { g, h, x, dx };
    };
    // per sample, every kind whose bit is set gets an equal share of the lane's height
    const drawKinds = (c, bitsOf, kinds) => {
      const { g, h, x, dx } = laneCanvas(c);
      for (let i = 0; i < M; i++) {
        const bits = bitsOf[i];
        if (!bits) continue;
        const here = kinds.filter((k) => bits & k.bit);
        const hk = h / here.length;
        here.forEach((k, j) => {
          g.fillStyle = k.color;
          g.fillRect(x(i) - dx / 2, j * hk, dx + 0.5, hk + 0.5);
        });
      }
    };
    const draw = () => {
      for (const lane of this.lanes) drawKinds(lane.canvas, lane.robot.status, d.status_bits);
      if (this.objectLane) drawKinds(this.objectLane, d.object_lane.bits, d.object_lane.kinds);
      if (this.cellLane) {
        const { g, h, x, dx } = laneCanvas(this.cellLane);
        const it = d.interference;
        const ds = it.min_distance.filter((v) => v !== null);
        const top = Math.max(it.threshold * 2, ...ds.map((v) => Math.max(v, 0)), 1e-9);
        const yOf = (v) => h - 1 - (Math.min(Math.max(v, 0), top) / top) * (h - 2);
        for (let i = 0; i < M; i++) {
          if (it.below[i]) {
            g.fillStyle = d.status_bits.find((s) => s.name === "COLLISION")?.color || RED;
            g.fillRect(x(i) - dx / 2, 0, dx + 0.5, h);
          }
        }
        g.strokeStyle = CLOSEST_COLOR;
        g.lineWidth = 1.2;
        g.beginPath();
        let pen = false;
        for (let i = 0; i < M; i++) {
          const v = it.min_distance[i];
          if (v === null) { pen = false; continue; }
          if (pen) g.lineTo(x(i), yOf(v)); else g.moveTo(x(i), yOf(v));
          pen = true;
        }
        g.stroke();
      }
      this.placeCursor();
    };
    this.drawStrip = draw;
    draw();
    window.addEventListener("resize", draw);
  }

  placeCursor() {
    const track = this.slider;
    if (!this.cursor || !track) return;
    const tb = track.getBoundingClientRect();
    const pb = this.cursor.parentElement.getBoundingClientRect();
    const f = this.M > 1 ? this.frame / (this.M - 1) : 0;
    // the range input's thumb travels its width less the thumb itself (about 16 px)
    const x = tb.left - pb.left + 8 + f * Math.max(tb.width - 16, 0);
    this.cursor.style.left = `${x}px`;
  }

  // --- scene ----------------------------------------------------------------------------
  buildScene() {
    const d = this.data;
    const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.outputColorSpace = SRGBColorSpace;
    this.view.appendChild(renderer.domElement);
    this.renderer = renderer;

    const scene = new Scene();
    scene.background = new Color("#eef1f5");
    this.scene = scene;

    const b = d.bounds;
    this.center = new Vector3((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
    this.radius = Math.max(0.2, 0.5 * Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]));

    const camera = new PerspectiveCamera(40, 1, this.radius / 100, this.radius * 100);
    camera.up.set(0, 0, 1);   // the reference frame is z-up (before the controls read it)
    this.camera = camera;
    const controls = new OrbitControls(camera, renderer.domElement);
    controls.enableDamping = false;
    controls.addEventListener("change", () => this.requestRender());
    this.controls = controls;

    scene.add(new HemisphereLight("#ffffff", "#8d8a80", 1.6));
    scene.add(new AmbientLight("#ffffff", 0.35));
    const sun = new DirectionalLight("#ffffff", 2.0);
    sun.position.set(-1.5, -1.0, 3.0).multiplyScalar(this.radius * 2).add(this.center);
    sun.target.position.copy(this.center);
    scene.add(sun, sun.target);
    const fill = new DirectionalLight("#dfe8ff", 0.6);
    fill.position.set(2.0, 1.5, 1.0).multiplyScalar(this.radius * 2).add(this.center);
    scene.add(fill);

    // floor and grid (GridHelper lies in the xz plane: turn it into the xy plane)
    const floorZ = d.floor_z === null ? b[2] : d.floor_z;
    const size = Math.ceil(this.radius * 4 * 10) / 10;
    const grid = new GridHelper(size, Math.round(size / 0.05), "#8b95a1", "#c9cfd6");
    grid.rotation.x = Math.PI / 2;
    grid.position.set(this.center.x, this.center.y, floorZ + 1e-4);
    scene.add(grid);
    this.grid = grid;
    if (d.floor_z !== null) {
      const floor = new Mesh(new PlaneGeometry(size, size),
        new MeshStandardMaterial({ color: "#dde2e8", roughness: 0.95 }));
      floor.position.set(this.center.x, this.center.y, floorZ - 1e-4);
      scene.add(floor);
    }

    const axisLen = Math.max(0.05, this.radius * 0.25);
    this.refAxes = labelledAxes(axisLen, true);
    scene.add(this.refAxes);

    // obstacles
    for (const ob of d.obstacles) {
      const h = ob.half_extents;
      const geom = ob.mesh ? meshGeometry(ob.mesh) : new BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
      const m = new Mesh(geom,
        new MeshStandardMaterial({ color: "#7d8894", roughness: 0.8, transparent: true,
          opacity: 0.55 }));
      m.matrixAutoUpdate = false;
      poseMatrix(ob.pose, 0, m.matrix);
      scene.add(m);
    }

    const resize = () => {
      const w = this.view.clientWidth || window.innerWidth;
      const h = this.view.clientHeight || window.innerHeight;
      renderer.setSize(w, h, false);
      renderer.domElement.style.width = "100%";
      renderer.domElement.style.height = "100%";
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      this.requestRender();
    };
    window.addEventListener("resize", resize);
    resize();
  }

  buildRobots() {
    const d = this.data;
    const unitCyl = new CylinderGeometry(1, 1, 1, 24, 1);
    const unitSphere = new SphereGeometry(1, 24, 16);
    const unitBox = new BoxGeometry(1, 1, 1);
    const axisLen = Math.max(0.03, this.radius * 0.12);
    // visual meshes: one geometry per mesh set, shared by the robots of one URDF chain
    const sets = (d.mesh_sets || []).map((set) => set.map((m) => packedGeometry(m)));
    this.linkMeshCount = 0;
    this.robots = d.robots.map((r) => {
      const mat = new MeshStandardMaterial({ color: r.color, roughness: 0.45, metalness: 0.15 });
      const dark = new MeshStandardMaterial({ color: new Color(r.color).multiplyScalar(0.55),
        roughness: 0.5, metalness: 0.2 });
      const red = new MeshStandardMaterial({ color: RED, roughness: 0.4, emissive: "#5a0008" });
      const group = new Group();
      this.scene.add(group);

      // base plate below the base frame
      const base = new Group();
      base.matrixAutoUpdate = false;
      poseMatrix(r.base, 0, base.matrix);
      const plateR = r.base_radius;
      const plate = new Mesh(unitCyl, dark);
      plate.scale.set(plateR, r.base_height, plateR);
      plate.rotation.x = Math.PI / 2;
      plate.position.z = -r.base_height / 2;
      base.add(plate);
      const baseAxes = labelledAxes(axisLen, false);
      base.add(baseAxes);
      group.add(base);

      // link meshes, each in one joint frame (0: the base link); links with a mesh are not
      // drawn as capsules
      const meshLinks = new Set();
      const linkMeshes = [];
      let baseMesh = false;
      if (r.meshes && r.meshes.set >= 0 && sets[r.meshes.set]) {
        const meshMat = new MeshStandardMaterial({ color: r.color, roughness: 0.5,
          metalness: 0.15, side: DoubleSide });
        const meshRed = new MeshStandardMaterial({ color: RED, roughness: 0.4,
          emissive: "#5a0008", side: DoubleSide });
        r.meshPoses = new Float32Array(b64Buffer(r.meshes.poses));
        r.meshes.frames.forEach((k, j) => {
          const holder = new Group();
          holder.matrixAutoUpdate = false;
          const mesh = new Mesh(sets[r.meshes.set][j], meshMat);
          mesh.userData.coopsimLinkMesh = true;
          holder.add(mesh);
          group.add(holder);
          linkMeshes.push({ holder, mesh, slot: j, link: k - 1, mat: meshMat, red: meshRed });
          if (k === 0) baseMesh = true;
          else meshLinks.add(k - 1);
          this.linkMeshCount += 1;
        });
      }
      if (baseMesh) plate.visible = false;

      const segs = r.segment_radius.map(() => {
        const m = new Mesh(unitCyl, mat);
        group.add(m);
        return m;
      });
      const joints = r.joint_points.map(() => {
        const m = new Mesh(unitSphere, dark);
        group.add(m);
        return m;
      });

      // gripper: palm and two fingers in the tool frame (tool z = approach)
      const tool = new Group();
      tool.matrixAutoUpdate = false;
      const g = r.gripper;
      const palm = new Mesh(unitBox, dark);
      palm.scale.set(g.width, g.span, g.thickness);
      palm.position.z = -g.finger - g.thickness / 2;
      tool.add(palm);
      const fingers = [-1, 1].map((s) => {
        const f = new Mesh(unitBox, mat);
        f.scale.set(g.width * 0.7, g.thickness, g.finger);
        f.position.set(0, s * (g.span / 2 - g.thickness / 2), -g.finger / 2);
        tool.add(f);
        return f;
      });
      const toolAxes = labelledAxes(axisLen, false);
      tool.add(toolAxes);
      group.add(tool);

      // traced tool path
      const P = r.tool;
      const pts = [];
      for (let i = 0; i < this.M; i++) pts.push(P[12 * i + 3], P[12 * i + 7], P[12 * i + 11]);
      const pg = new BufferGeometry();
      pg.setAttribute("position", new Float32BufferAttribute(pts, 3));
      const path = new Line(pg, new LineBasicMaterial({ color: r.color }));
      group.add(path);

      return { spec: r, mat, dark, red, segs, joints, tool, palm, fingers, baseAxes, toolAxes,
        path, nPts: r.segment_radius.length + 1, linkMeshes, meshLinks };
    });
  }

  buildObject() {
    const o = this.data.object;
    const s = o.size;
    let geom;
    if (o.shape === "mesh" && o.mesh) {
      geom = meshGeometry(o.mesh);
    } else if (o.shape === "cylinder") {
      geom = new CylinderGeometry(s[0], s[0], s[1], 40, 1);
      geom.rotateX(Math.PI / 2);          // three's cylinder axis is y; the object's is z
    } else {
      geom = new BoxGeometry(s[0], s[1], s[2]);
    }
    const mesh = new Mesh(geom, new MeshStandardMaterial({ color: OBJECT_COLOR, roughness: 0.6 }));
    const group = new Group();
    group.matrixAutoUpdate = false;
    group.add(mesh);
    // orientation marks, so that a turn of a symmetric solid shows: a dark stripe down
    // the cylinder's side at +x and a tick from the centre to +x on its top face (a box:
    // the tick on its top face)
    const markMat = new MeshStandardMaterial({ color: MARK_COLOR, roughness: 0.7 });
    this.objectMarks = [];
    if (o.shape === "cylinder") {
      const r = s[0];
      const L = s[1];
      const w = Math.max(r * 0.22, 1e-4);
      const stripe = new Mesh(new BoxGeometry(w * 0.5, w, L * 1.004), markMat);
      stripe.position.set(r, 0, 0);
      const tick = new Mesh(new BoxGeometry(r, w, w * 0.5), markMat);
      tick.position.set(r / 2, 0, L / 2);
      group.add(stripe, tick);
      this.objectMarks.push(stripe, tick);
    } else if (o.shape !== "mesh") {
      const w = Math.max(Math.min(s[0], s[1]) * 0.12, 1e-4);
      const tick = new Mesh(new BoxGeometry(s[0] / 2, w, w * 0.5), markMat);
      tick.position.set(s[0] / 4, 0, s[2] / 2);
      group.add(tick);
      this.objectMarks.push(tick);
    }
    this.objAxes = labelledAxes(Math.max(0.03, this.radius * 0.15), true, "\u2032");
    group.add(this.objAxes);
    this.scene.add(group);
    this.object = group;
  }

  // the closest pair at the selected sample: a line between its witness points, end
  // dots and a label with the distance (file unit) and the pair's names
  buildClosest() {
    const it = this.data.interference;
    this.closest = null;
    if (!it || !it.witness) return;
    const mat = new MeshStandardMaterial({ color: CLOSEST_COLOR, roughness: 0.4,
      emissive: "#40002c" });
    const r = Math.max(this.radius * 0.003, 1e-4);
    const line = new Mesh(new CylinderGeometry(r, r, 1, 8, 1), mat);
    const dots = [0, 1].map(() => new Mesh(new SphereGeometry(r * 2.2, 12, 8), mat));
    const group = new Group();
    group.add(line, ...dots);
    this.scene.add(group);
    this.closest = { group, line, dots, a: new Vector3(), b: new Vector3(), text: "" };
  }

  applyToggles() {
    const t = this.toggles;
    this.refAxes.visible = t.refFrame.checked;
    this.objAxes.visible = t.objectFrame.checked;
    if (this.closest) this.closest.group.visible = t.closest.checked;
    this.closestLabel.style.display = this.closest && t.closest.checked ? "" : "none";
    this.grid.visible = t.grid.checked;
    for (const r of this.robots) {
      r.baseAxes.visible = t.baseFrames.checked;
      r.toolAxes.visible = t.toolFrames.checked;
      r.path.visible = t.paths.checked;
    }
  }

  // the 8 corners of the cell's bounding box (robots over their motion, the object along
  // its path, obstacles, the floor under them)
  boundsCorners() {
    const b = this.data.bounds;
    const out = [];
    for (const x of [b[0], b[3]]) for (const y of [b[1], b[4]]) for (const z of [b[2], b[5]]) {
      out.push(new Vector3(x, y, z));
    }
    return out;
  }

  // put the camera on the preset's direction at the distance where every corner of the
  // bounding box is inside the picture, above the controls panel and below the top edge
  setPreset(name) {
    const spec = PRESETS[name] || PRESETS.front;
    this.preset = PRESETS[name] ? name : "front";
    const c = this.center;
    const back = new Vector3(...spec.dir).normalize();          // target -> camera
    const up = new Vector3(0, 0, 1);            // the camera's up (OrbitControls keep it)
    const right = new Vector3().crossVectors(back, up).negate().normalize();
    const upv = new Vector3().crossVectors(right, back).negate().normalize();
    const cam = this.camera;
    const H = this.view.clientHeight || window.innerHeight;
    const panel = this.controlsPanel ? this.controlsPanel.getBoundingClientRect().height + 20 : 0;
    // the free band of the picture in normalised device coordinates
    const yTop = 0.92;
    const yBottom = Math.min(-1 + (2 * panel) / Math.max(H, 1) + 0.06, -0.2);
    const xLim = 0.92;
    const tv = Math.tan((cam.fov * Math.PI) / 360);
    const th = tv * cam.aspect;
    let dist = 1e-3;
    const rel = new Vector3();
    for (const p of this.boundsCorners()) {
      rel.copy(p).sub(c);
      const x = rel.dot(right);
      const y = rel.dot(upv);
      const z = rel.dot(back);                  // towards the camera
      dist = Math.max(dist, z + Math.abs(x) / (xLim * th));
      dist = Math.max(dist, z + (y >= 0 ? y / (yTop * tv) : -y / (-yBottom * tv)));
    }
    dist *= 1.02;
    cam.position.copy(c).addScaledVector(back, dist);
    cam.near = Math.max(dist / 1000, 1e-4);
    cam.far = dist + this.radius * 20;
    cam.updateProjectionMatrix();
    this.controls.target.copy(c);
    this.controls.update();
    document.body.dataset.view = this.preset;
    this.requestRender();
  }

  // the camera as plain numbers (for tests and scripts)
  cameraState() {
    const cam = this.camera;
    cam.updateMatrixWorld();
    const r = this.renderer.domElement.getBoundingClientRect();
    return { position: cam.position.toArray(), target: this.controls.target.toArray(),
      up: cam.up.toArray(), fov: cam.fov, aspect: cam.aspect, width: r.width, height: r.height,
      view: cam.matrixWorldInverse.toArray(), projection: cam.projectionMatrix.toArray(),
      panelTop: this.controlsPanel.getBoundingClientRect().top - r.top,
      bounds: this.data.bounds.slice() };
  }

  // --- per-frame update -------------------------------------------------------------------
  updateRobot(r, i) {
    const s = r.spec;
    const P = s.points;
    const base = i * r.nPts * 3;
    const a = this.tmpA;
    const b = this.tmpB;
    const status = s.status[i];
    const coll = s.collision ? s.collision[i] : 0;
    // red whole robot for any status bit, except a collision whose links are known
    const collisionOnly = status === s.collision_bit && s.collision !== null && coll !== 0;
    const allRed = status !== 0 && !collisionOnly;
    r.segs.forEach((m, k) => {
      a.set(P[base + 3 * k], P[base + 3 * k + 1], P[base + 3 * k + 2]);
      b.set(P[base + 3 * k + 3], P[base + 3 * k + 4], P[base + 3 * k + 5]);
      const len = a.distanceTo(b);
      const rad = s.segment_radius[k];
      if (len < 1e-6 || rad <= 0 || r.meshLinks.has(s.segment_link[k])) {
        m.visible = false;
        return;
      }
      m.visible = true;
      m.position.copy(a).add(b).multiplyScalar(0.5);
      this.tmpQ.setFromUnitVectors(Y_AXIS, b.sub(a).divideScalar(len));
      m.quaternion.copy(this.tmpQ);
      m.scale.set(rad, len, rad);
      const link = s.segment_link[k];
      const linkRed = coll !== 0 && link >= 0 && ((coll >> link) & 1) === 1;
      m.material = allRed || linkRed ? r.red : r.mat;
    });
    r.joints.forEach((m, k) => {
      const p = s.joint_points[k];
      m.position.set(P[base + 3 * p], P[base + 3 * p + 1], P[base + 3 * p + 2]);
      const rad = s.joint_radius[k];
      // joint sphere k sits between links k - 1 and k: hidden where a mesh draws either
      m.visible = rad > 0 && !r.meshLinks.has(k - 1) && !r.meshLinks.has(k);
      m.scale.setScalar(Math.max(rad, 1e-6));
      m.material = allRed ? r.red : r.dark;
    });
    if (r.linkMeshes.length) {
      const nf = s.meshes.frames.length;
      for (const lm of r.linkMeshes) {
        poseMatrix(s.meshPoses, 12 * (i * nf + lm.slot), lm.holder.matrix);
        lm.holder.matrixWorldNeedsUpdate = true;
        const linkRed = lm.link >= 0 && coll !== 0 && ((coll >> lm.link) & 1) === 1;
        lm.mesh.material = allRed || linkRed ? lm.red : lm.mat;
      }
    }
    poseMatrix(s.tool, 12 * i, r.tool.matrix);
    r.tool.matrixWorldNeedsUpdate = true;
    const toolRed = allRed || (coll !== 0 && ((coll >> s.tool_link) & 1) === 1);
    r.palm.material = toolRed ? r.red : r.dark;
    for (const f of r.fingers) f.material = toolRed ? r.red : r.mat;
  }

  setFrame(i) {
    i = Math.round(Number(i));
    if (!Number.isFinite(i)) return this.frame;
    i = Math.min(this.M - 1, Math.max(0, i));
    this.frame = i;
    const d = this.data;
    for (const r of this.robots) this.updateRobot(r, i);
    poseMatrix(d.object_pose, 12 * i, this.object.matrix);
    this.object.matrixWorldNeedsUpdate = true;
    this.updateClosest(i);
    this.slider.value = String(i);
    this.placeCursor();
    this.updateHud(i);
    document.body.dataset.frame = String(i);
    this.requestRender();
    return i;
  }

  updateClosest(i) {
    const cl = this.closest;
    const it = this.data.interference;
    if (!cl) return;
    const w = it.witness;
    const ok = it.has_witness ? it.has_witness[i] : it.min_distance[i] !== null;
    cl.group.visible = ok && this.toggles.closest.checked;
    cl.ok = ok;
    if (!ok) { cl.text = ""; this.closestLabel.textContent = ""; return; }
    cl.a.set(w[6 * i], w[6 * i + 1], w[6 * i + 2]);
    cl.b.set(w[6 * i + 3], w[6 * i + 4], w[6 * i + 5]);
    cl.dots[0].position.copy(cl.a);
    cl.dots[1].position.copy(cl.b);
    const len = cl.a.distanceTo(cl.b);
    cl.line.visible = len > 1e-9;
    if (len > 1e-9) {
      cl.line.position.copy(cl.a).add(cl.b).multiplyScalar(0.5);
      this.tmpA.copy(cl.b).sub(cl.a).divideScalar(len);
      cl.line.quaternion.setFromUnitVectors(Y_AXIS, this.tmpA);
      cl.line.scale.set(1, len, 1);
    }
    const dm = it.min_distance[i];
    const pair = it.pair[i] >= 0 ? it.pair_names[it.pair[i]] : null;
    cl.text = `${dm < 0 ? "overlap " : ""}${this.fmtLength(Math.abs(dm))}`;
    cl.pair = pair;
    this.closestLabel.replaceChildren(el("span", { class: "dist" }, cl.text));
    if (pair) this.closestLabel.appendChild(el("span", { class: "pair" }, ` ${pair[0]} / ${pair[1]}`));
  }

  fmtLength(v) {
    const dg = this.lengthUnit === "mm" ? 1 : this.lengthUnit === "m" ? 4 : 2;
    return `${fmt(v / this.lengthFactor, dg)} ${this.lengthUnit}`;
  }

  // the closest pair's label follows the middle of its line on the screen
  placeClosestLabel() {
    const cl = this.closest;
    if (!cl || !cl.ok) return;
    const r = this.renderer.domElement.getBoundingClientRect();
    this.tmpB.copy(cl.a).add(cl.b).multiplyScalar(0.5).project(this.camera);
    const x = ((this.tmpB.x + 1) / 2) * r.width;
    const y = ((1 - this.tmpB.y) / 2) * r.height;
    this.closestLabel.style.left = `${Math.round(x + 8)}px`;
    this.closestLabel.style.top = `${Math.round(y - 8)}px`;
  }

  updateHud(i) {
    const d = this.data;
    const t = d.t[i];
    this.hudTime.textContent = `t = ${fmt(t, 2)} s / ${fmt(d.t[this.M - 1], 2)} s` +
      `   (sample ${i + 1} of ${this.M})`;
    const ph = d.phases[d.phase[i]];
    this.hudPhase.textContent = `phase: ${d.phase_labels[ph] || ph}`;
    const o = d.object_pose;
    const f = this.lengthFactor;
    const dg = this.lengthUnit === "mm" ? 1 : this.lengthUnit === "m" ? 4 : 2;
    this.hudObject.textContent = `object at (${fmt(o[12 * i + 3] / f, dg)}, ` +
      `${fmt(o[12 * i + 7] / f, dg)}, ${fmt(o[12 * i + 11] / f, dg)}) ${this.lengthUnit}`;
    this.hudStatus.replaceChildren();
    for (const r of d.robots) {
      const bits = r.status[i];
      if (!bits) continue;
      const names = d.status_bits.filter((s) => bits & s.bit).map((s) => s.name);
      this.hudStatus.appendChild(el("div", { class: "bad" }, `${r.name}: ${names.join(", ")}`));
    }
    const ol = d.object_lane;
    if (ol && ol.bits[i]) {
      const kinds = ol.kinds.filter((k) => ol.bits[i] & k.bit).map((k) => k.name);
      this.hudStatus.appendChild(el("div", { class: "bad", id: "hud-object-status" },
        `${d.object.name || "object"}: touches ${kinds.join(", ")}`));
    }
  }

  // --- rendering / playback ------------------------------------------------------------------
  requestRender() {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.renderNow();
    });
  }

  renderNow() {
    this.renderer.render(this.scene, this.camera);
    this.placeClosestLabel();
  }

  togglePlay() {
    if (this.playing) this.pause();
    else this.play();
  }

  play() {
    const d = this.data;
    if (this.frame >= this.M - 1) this.setFrame(0);
    this.playing = true;
    this.playTime = d.t[this.frame];
    this.lastTick = null;
    this.playBtn.textContent = "❚❚ pause";
    const tick = (now) => {
      if (!this.playing) return;
      if (this.lastTick !== null) this.playTime += ((now - this.lastTick) / 1000) * this.speed;
      this.lastTick = now;
      let i = this.frame;
      while (i < this.M - 1 && d.t[i + 1] <= this.playTime) i++;
      if (i !== this.frame) this.setFrame(i);
      if (i >= this.M - 1) { this.pause(); return; }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    this.playBtn.textContent = "▶ play";
  }
}

// ---------------------------------------------------------------------------------------
function frameFromHash(times) {
  // #frame=N: the N-th displayed sample; #t=SECONDS: the displayed sample nearest that time
  const m = /(?:^|[#&])frame=(-?\d+)/.exec(window.location.hash);
  if (m) return Number(m[1]);
  const mt = /(?:^|[#&])t=(-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)/.exec(window.location.hash);
  return mt ? frameAtTime(times, Number(mt[1])) : null;
}

function viewFromHash() {
  const m = /(?:^|[#&])view=(front|side|top|iso)\b/.exec(window.location.hash);
  return m ? m[1] : null;
}

function frameAtTime(times, t) {
  let best = 0;
  for (let i = 1; i < times.length; i++) {
    if (Math.abs(times[i] - t) < Math.abs(times[best] - t)) best = i;
  }
  return best;
}

function start() {
  const api = { ready: false, nFrames: 0, error: null, frame: 0,
    setFrame: () => 0, setTime: () => 0, play: () => {}, pause: () => {} };
  window.coopsimViewer = api;
  const root = document.getElementById("coopsim-root") || document.body;
  try {
    const node = document.getElementById("coopsim-data");
    const data = JSON.parse(node.textContent);
    document.title = data.title;
    const v = new Viewer(data, root);
    v.applyToggles();
    api.nFrames = v.M;
    api.linkMeshCount = v.linkMeshCount;
    document.body.dataset.linkMeshes = String(v.linkMeshCount);
    api.setFrame = (i) => {
      api.frame = v.setFrame(i);
      v.renderNow();
      return api.frame;
    };
    api.play = () => v.play();
    api.pause = () => v.pause();
    api.viewer = v;
    api.setTime = (t) => api.setFrame(frameAtTime(data.t, t));
    api.setView = (name) => { v.setPreset(name); v.renderNow(); return v.preset; };
    api.camera = () => v.cameraState();
    api.closest = () => (v.closest && v.closest.ok ? {
      a: v.closest.dots[0].position.toArray(), b: v.closest.dots[1].position.toArray(),
      text: v.closest.text, pair: v.closest.pair, visible: v.closest.group.visible } : null);
    api.axisLabels = () => v.refAxes.userData.labels.concat(v.objAxes.userData.labels)
      .map((sp) => { sp.updateMatrixWorld(); return { text: sp.userData.text,
        position: new Vector3().setFromMatrixPosition(sp.matrixWorld).toArray() }; });
    const initial = frameFromHash(data.t);
    api.setFrame(initial === null ? 0 : initial);
    window.addEventListener("hashchange", () => {
      const f = frameFromHash(data.t);
      if (f !== null) { v.pause(); api.setFrame(f); }
      const vw = viewFromHash();
      if (vw) api.setView(vw);
    });
    requestAnimationFrame(() => {
      v.drawStrip();
      // the fit needs the laid-out controls panel: choose the view after the first layout
      v.setPreset(viewFromHash() || "front");
      v.renderNow();
      api.ready = true;
      document.body.dataset.nFrames = String(v.M);
      document.body.dataset.ready = "1";
    });
  } catch (err) {
    api.error = String(err && err.message ? err.message : err);
    document.body.dataset.error = api.error;
    root.appendChild(el("div", { id: "error", class: "panel" }, `viewer error: ${api.error}`));
    throw err;
  }
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
