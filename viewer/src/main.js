// coopsim viewer: draws a planned multi-robot task from the JSON embedded in the page.
//
// Data format: see coopsim.viz.data.viewer_data (Python). Poses are flat rows of a 3x4
// matrix [R | p] (12 numbers), positions in metres, the reference frame is z-up.
// Every name or text that comes from a task file goes into the DOM with textContent.
import {
  AmbientLight,
  AxesHelper,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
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
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const RED = "#e0162b";
const OBJECT_COLOR = "#c9a063";
const PHASE_COLORS = ["#9aa5b1", "#5b8def", "#2fb380", "#e6a23c", "#b07cd8", "#7f8c8d"];
const Y_AXIS = new Vector3(0, 1, 0);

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
    badRow.appendChild(el("span", {}, "status flag / collision"));
    legend.appendChild(badRow);

    legend.appendChild(el("div", { class: "head" }, "Show"));
    this.toggles = {};
    for (const [key, label, on] of [["refFrame", "reference frame", true],
      ["baseFrames", "base frames", false], ["objectFrame", "object frame", true],
      ["toolFrames", "tool frames", false], ["paths", "tool paths", true],
      ["grid", "floor grid", true]]) {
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
    this.strip = el("canvas", { id: "strip", height: "14" });
    tl.append(this.slider, this.strip);
    const cams = el("div", { id: "cams" });
    for (const [p, label, tip] of [["front", "front", "looking along +x"],
      ["side", "side", "looking along +y"], ["top", "top", "looking down -z"]]) {
      const b = el("button", { "data-preset": p, title: tip }, label);
      b.addEventListener("click", () => this.setPreset(p));
      cams.appendChild(b);
    }
    bar.append(this.playBtn, speedSel, tl, cams);
    root.appendChild(bar);

    window.addEventListener("keydown", (ev) => {
      if (ev.target && ev.target.tagName === "INPUT" && ev.target.type !== "range") return;
      if (ev.code === "Space") { ev.preventDefault(); this.togglePlay(); }
      else if (ev.code === "ArrowRight") { this.pause(); this.setFrame(this.frame + 1); }
      else if (ev.code === "ArrowLeft") { this.pause(); this.setFrame(this.frame - 1); }
    });
  }

  buildTimelineStrip() {
    const d = this.data;
    const draw = () => {
      const w = Math.max(50, this.slider.clientWidth || 600);
      this.strip.width = w;
      const g = this.strip.getContext("2d");
      g.clearRect(0, 0, w, 14);
      const M = this.M;
      const x = (i) => (M > 1 ? (i / (M - 1)) * (w - 1) : 0);
      const dx = M > 1 ? Math.max(1, w / (M - 1)) : w;
      for (let i = 0; i < M; i++) {           // phases: top band
        g.fillStyle = PHASE_COLORS[d.phase[i] % PHASE_COLORS.length];
        g.fillRect(x(i) - dx / 2, 0, dx + 0.5, 6);
      }
      g.fillStyle = RED;                      // any robot's status bit: bottom band
      for (let i = 0; i < M; i++) {
        if (d.robots.some((r) => r.status[i] !== 0)) g.fillRect(x(i) - dx / 2, 7, dx + 0.5, 7);
      }
    };
    this.drawStrip = draw;
    draw();
    window.addEventListener("resize", draw);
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
    this.refAxes = new AxesHelper(axisLen);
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
      const baseAxes = new AxesHelper(axisLen);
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
      const toolAxes = new AxesHelper(axisLen);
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
    this.objAxes = new AxesHelper(Math.max(0.03, this.radius * 0.15));
    group.add(this.objAxes);
    this.scene.add(group);
    this.object = group;
  }

  applyToggles() {
    const t = this.toggles;
    this.refAxes.visible = t.refFrame.checked;
    this.objAxes.visible = t.objectFrame.checked;
    this.grid.visible = t.grid.checked;
    for (const r of this.robots) {
      r.baseAxes.visible = t.baseFrames.checked;
      r.toolAxes.visible = t.toolFrames.checked;
      r.path.visible = t.paths.checked;
    }
  }

  setPreset(name) {
    const c = this.center;
    const dist = this.radius * 2.6;
    const dir = { front: [-1, 0, 0.35], side: [0, -1, 0.35], top: [0, -1e-3, 1] }[name] ||
      [-1, 0, 0.35];
    const v = new Vector3(...dir).normalize().multiplyScalar(dist);
    this.camera.position.copy(c).add(v);
    this.controls.target.copy(c);
    this.controls.update();
    this.requestRender();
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
    this.slider.value = String(i);
    this.updateHud(i);
    document.body.dataset.frame = String(i);
    this.requestRender();
    return i;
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
  }

  // --- rendering / playback ------------------------------------------------------------------
  requestRender() {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.renderer.render(this.scene, this.camera);
    });
  }

  renderNow() {
    this.renderer.render(this.scene, this.camera);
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
    const initial = frameFromHash(data.t);
    api.setFrame(initial === null ? 0 : initial);
    window.addEventListener("hashchange", () => {
      const f = frameFromHash(data.t);
      if (f !== null) { v.pause(); api.setFrame(f); }
    });
    requestAnimationFrame(() => {
      v.drawStrip();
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
