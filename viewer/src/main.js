// The strider plan viewer: a three.js scene of a plan.json inlined in the page as
// <script id="strider-plan" type="application/json">. Z is up (the plan's world frame).
// Exposes window.striderScene for tests: { footholds, swingPaths, setTime(t), time, duration, ready }.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildScene, stateAt, LEG_COLOURS } from './scene.js';

function showError(msg) {
  const el = document.getElementById('strider-error');
  if (el) { el.textContent = msg; el.style.display = 'block'; }
}

function hex(c) {
  return '#' + c.toString(16).padStart(6, '0');
}

function regionMesh(vertices, material) {
  // A plate: the polygon extruded 1 cm downwards, fanned from vertex 0 (regions are convex).
  // Hand-written because regions may be tilted: three's ShapeGeometry works in the xy-plane only.
  const depth = 0.01;
  const n = vertices.length;
  const pos = [];
  const top = vertices.map((v) => [v[0], v[1], v[2]]);
  const bot = vertices.map((v) => [v[0], v[1], v[2] - depth]);
  for (let i = 1; i + 1 < n; i++) {
    pos.push(...top[0], ...top[i], ...top[i + 1]);
    pos.push(...bot[0], ...bot[i + 1], ...bot[i]);
  }
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    pos.push(...top[i], ...bot[i], ...bot[j]);
    pos.push(...top[i], ...bot[j], ...top[j]);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  g.computeVertexNormals();
  return new THREE.Mesh(g, material);
}

function start() {
  const dataEl = document.getElementById('strider-plan');
  let plan;
  let scene;
  try {
    plan = JSON.parse(dataEl.textContent);
    scene = buildScene(plan);
  } catch (e) {
    showError(String(e.message || e));
    window.striderScene = { ready: false, error: String(e.message || e) };
    return;
  }
  const view = document.getElementById('strider-view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(view.clientWidth, view.clientHeight);
  view.appendChild(renderer.domElement);

  const world = new THREE.Scene();
  world.background = new THREE.Color(0xf4f4f0);
  world.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(1, -2, 3);
  world.add(sun);

  // Terrain.
  const plate = new THREE.MeshLambertMaterial({ color: 0xd8d8cc, side: THREE.DoubleSide });
  const edge = new THREE.LineBasicMaterial({ color: 0x555555 });
  const bounds = new THREE.Box3();
  for (const r of scene.regions) {
    const m = regionMesh(r.vertices, plate);
    world.add(m);
    bounds.expandByObject(m);
    const pts = r.vertices.concat([r.vertices[0]]).map((v) => new THREE.Vector3(v[0], v[1], v[2] + 0.0005));
    world.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), edge));
  }

  // Footholds, coloured by leg.
  const footholdGroup = new THREE.Group();
  const footGeom = new THREE.CylinderGeometry(0.008, 0.008, 0.002, 16).rotateX(Math.PI / 2);
  for (const f of scene.footholds) {
    const m = new THREE.Mesh(footGeom, new THREE.MeshLambertMaterial({ color: f.colour }));
    m.position.set(f.position[0], f.position[1], f.position[2] + 0.001);
    m.userData = { leg: f.leg, phase: f.phase };
    footholdGroup.add(m);
  }
  world.add(footholdGroup);

  // Swing paths (plan.json's `swing` knots), thin lines in the leg's colour.
  let swingCount = 0;
  scene.legs.forEach((leg, i) => {
    const mat = new THREE.LineBasicMaterial({ color: LEG_COLOURS[i % LEG_COLOURS.length], transparent: true, opacity: 0.5 });
    for (const sw of scene.paths[leg].swings) {
      if (!sw.knots) continue;
      const pts = sw.knots.map((q) => new THREE.Vector3(...q.position));
      world.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), mat));
      swingCount++;
    }
  });

  // CoM path.
  const comPts = scene.samples.map((s) => new THREE.Vector3(...s.com));
  world.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(comPts), new THREE.LineBasicMaterial({ color: 0x222222 })));
  for (const p of comPts) bounds.expandByPoint(p);

  // Trunk, CoM marker, legs, feet, support polygon.
  const hipsXY = Object.values(scene.hips);
  const len = Math.max(0.1, 2 * Math.max(...hipsXY.map((h) => Math.abs(h[0]))));
  const wid = Math.max(0.05, 2 * Math.max(...hipsXY.map((h) => Math.abs(h[1]))) * 0.8);
  const trunk = new THREE.Mesh(new THREE.BoxGeometry(len, wid, 0.03), new THREE.MeshLambertMaterial({ color: 0x6688aa, transparent: true, opacity: 0.55 }));
  world.add(trunk);
  const comMarkerMat = new THREE.MeshLambertMaterial({ color: 0x00ff00 });
  const comMarker = new THREE.Mesh(new THREE.SphereGeometry(0.012, 20, 14), comMarkerMat);
  world.add(comMarker);
  const legLines = {};
  const feetMeshes = {};
  scene.legs.forEach((leg, i) => {
    const c = LEG_COLOURS[i % LEG_COLOURS.length];
    const g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
    legLines[leg] = new THREE.Line(g, new THREE.LineBasicMaterial({ color: c }));
    world.add(legLines[leg]);
    feetMeshes[leg] = new THREE.Mesh(new THREE.SphereGeometry(0.007, 12, 8), new THREE.MeshLambertMaterial({ color: c }));
    world.add(feetMeshes[leg]);
  });
  const supportMat = new THREE.MeshBasicMaterial({ color: 0x3399ff, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false });
  const support = new THREE.Mesh(new THREE.BufferGeometry(), supportMat);
  world.add(support);
  const supportEdge = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x1166cc }));
  world.add(supportEdge);

  // Camera.
  const centre = bounds.getCenter(new THREE.Vector3());
  const size = bounds.getSize(new THREE.Vector3()).length();
  const camera = new THREE.PerspectiveCamera(40, view.clientWidth / view.clientHeight, 0.005, 50);
  camera.up.set(0, 0, 1);
  camera.position.set(centre.x - 0.15 * size, centre.y - 0.55 * size, centre.z + 0.35 * size);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  // Legend.
  const legend = document.getElementById('strider-legend');
  legend.innerHTML = scene.legs.map((l, i) => `<span><i style="background:${hex(LEG_COLOURS[i % LEG_COLOURS.length])}"></i>${l}</span>`).join('')
    + '<span><i style="background:#3399ff"></i>support polygon</span><span><i style="background:#222"></i>CoM path</span>'
    + '<span><i style="background:linear-gradient(90deg,#f00,#ff0,#0f0)"></i>CoM: CWC margin</span>';

  // Margin-over-time plot.
  const plotCanvas = document.getElementById('strider-margin');
  const ctx = plotCanvas.getContext('2d');
  const ms = scene.samples.map((s) => (typeof s.cwc_margin === 'number' ? s.cwc_margin : NaN));
  const finite = ms.filter(Number.isFinite);
  const mMin = Math.min(0, ...finite);
  const mMax = Math.max(1e-9, ...finite);
  const tEnd = scene.t0 + scene.duration;
  function drawPlot(t) {
    const w = plotCanvas.width;
    const h = plotCanvas.height;
    const x = (tt) => 30 + ((tt - scene.t0) / (scene.duration || 1)) * (w - 40);
    const y = (m) => h - 15 - ((m - mMin) / (mMax - mMin)) * (h - 25);
    ctx.clearRect(0, 0, w, h);
    ctx.strokeStyle = '#bbb';
    ctx.beginPath(); ctx.moveTo(x(scene.t0), y(0)); ctx.lineTo(x(tEnd), y(0)); ctx.stroke();
    ctx.strokeStyle = '#2a7';
    ctx.beginPath();
    scene.samples.forEach((s, i) => { if (Number.isFinite(ms[i])) { if (i === 0) ctx.moveTo(x(s.t), y(ms[i])); else ctx.lineTo(x(s.t), y(ms[i])); } });
    ctx.stroke();
    ctx.strokeStyle = '#c00';
    ctx.beginPath(); ctx.moveTo(x(t), 5); ctx.lineTo(x(t), h - 15); ctx.stroke();
    ctx.fillStyle = '#333';
    ctx.font = '11px sans-serif';
    ctx.fillText(`CWC margin (max ${mMax.toFixed(2)})`, 32, 12);
    ctx.fillText('t [s]', w - 30, h - 2);
  }
  plotCanvas.addEventListener('click', (ev) => {
    const r = plotCanvas.getBoundingClientRect();
    const f = (ev.clientX - r.left - 30) / (r.width - 40);
    setTime(scene.t0 + Math.min(1, Math.max(0, f)) * scene.duration);
  });

  const slider = document.getElementById('strider-time');
  const label = document.getElementById('strider-time-label');
  const playBtn = document.getElementById('strider-play');
  let time = scene.t0;
  let playing = false;

  function setTime(t) {
    time = Math.min(tEnd, Math.max(scene.t0, t));
    const st = stateAt(scene, time);
    trunk.position.set(...st.com);
    trunk.rotation.set(0, 0, st.yaw);
    comMarker.position.set(...st.com);
    comMarkerMat.color.setHex(st.colour);
    const cy = Math.cos(st.yaw);
    const sy = Math.sin(st.yaw);
    for (const leg of scene.legs) {
      const h = scene.hips[leg];
      const hip = new THREE.Vector3(st.com[0] + cy * h[0] - sy * h[1], st.com[1] + sy * h[0] + cy * h[1], st.com[2]);
      const foot = new THREE.Vector3(...st.feet[leg].position);
      legLines[leg].geometry.setFromPoints([hip, foot]);
      feetMeshes[leg].position.copy(foot);
    }
    const poly = st.support;
    const z = st.supportZ + 0.002;
    if (poly.length >= 3) {
      const pos = [];
      for (let i = 1; i + 1 < poly.length; i++) pos.push(poly[0][0], poly[0][1], z, poly[i][0], poly[i][1], z, poly[i + 1][0], poly[i + 1][1], z);
      support.geometry.dispose();
      support.geometry = new THREE.BufferGeometry();
      support.geometry.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
      support.visible = true;
    } else {
      support.visible = false;
    }
    supportEdge.geometry.dispose();
    supportEdge.geometry = new THREE.BufferGeometry().setFromPoints(poly.map((p) => new THREE.Vector3(p[0], p[1], z)));
    slider.value = String(scene.duration > 0 ? Math.round(((time - scene.t0) / scene.duration) * 1000) : 0);
    const m = typeof st.margin === 'number' ? st.margin.toFixed(3) : 'n/a';
    label.textContent = `t = ${time.toFixed(3)} s / ${tEnd.toFixed(3)} s   CWC margin ${m}`;
    drawPlot(time);
    renderer.render(world, camera);
    window.striderScene.time = time;
  }

  slider.addEventListener('input', () => { setTime(scene.t0 + (Number(slider.value) / 1000) * scene.duration); });
  let last = null;
  function tick(now) {
    if (playing) {
      if (last !== null) {
        let t = time + (now - last) / 1000;
        if (t > tEnd) t = scene.t0;
        setTime(t);
      }
      last = now;
      requestAnimationFrame(tick);
    }
  }
  playBtn.addEventListener('click', () => {
    playing = !playing;
    playBtn.textContent = playing ? 'pause' : 'play';
    last = null;
    if (playing) requestAnimationFrame(tick);
  });
  controls.addEventListener('change', () => renderer.render(world, camera));
  window.addEventListener('resize', () => {
    camera.aspect = view.clientWidth / view.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(view.clientWidth, view.clientHeight);
    renderer.render(world, camera);
  });

  window.striderScene = {
    ready: true,
    footholds: footholdGroup.children.length,
    swingPaths: swingCount,
    legs: scene.legs.slice(),
    duration: scene.duration,
    t0: scene.t0,
    time,
    setTime,
    scene: world,
  };
  setTime(scene.t0);
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
