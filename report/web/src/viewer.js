// The 3D view of rollerworm's report.html (bundled with three.js into report/assets/viewer.js).
//
// The page holds the assembly as a base64 GLB in <script id="rw-model"> (rollerworm's own
// assembly.glb: root node "drive" turning the worm fixed frame Sn's z axis to +y, one node per
// part placed in Sn) and the view's figures as JSON in <script id="rw-view">:
//   worm_rate, wheel_rate: turn of the worm's / the wheel's parts about their own z axis per
//     radian of worm angle (the worm turns by phi1, the wheel by hand * i21 * phi1);
//   section: {normal: [x, y, z] in Sn, min, max, default} (mm along the normal), the plane
//     that cuts the mesh zone: what lies behind it (n . p < offset) is clipped away; switching
//     the section on turns the camera to face the cut (Home turns it back);
//   kinds: part kind -> label, in the order of the visibility checkboxes.
// Nothing is fetched: the model is parsed from the page itself.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

function decodeBase64(text) {
  const raw = atob(text.trim());
  const bytes = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
  return bytes.buffer;
}

function kindOf(name) {
  if (name === "worm") return "worm";
  if (name === "disk") return "disk";
  if (name.startsWith("roller")) return "roller";
  if (name.startsWith("pin")) return "pin";
  return "other";
}

// WebGL's renderer: null without WebGL, else {software}: a CPU rasteriser (SwiftShader,
// llvmpipe), which draws without antialiasing, 2.5 times faster per frame there
function webglRenderer() {
  try {
    const gl = document.createElement("canvas").getContext("webgl");
    if (!gl) return null;
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "";
    return { software: /swiftshader|llvmpipe|software/i.test(name) };
  } catch (e) {
    return null;
  }
}

function start() {
  const host = document.getElementById("rw-canvas");
  const view = JSON.parse(document.getElementById("rw-view").textContent);
  const gpu = webglRenderer();
  if (gpu === null) {
    host.textContent =
      "This browser has no WebGL, so the 3D view cannot be shown; the pictures below show the drive.";
    document.body.dataset.viewReady = "no-webgl";
    return;
  }
  const renderer = new THREE.WebGLRenderer({ antialias: !gpu.software });
  document.body.dataset.renderer = gpu.software ? "software" : "gpu";
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.localClippingEnabled = true;
  host.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(30, 1, 0.1, 1e5);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
  const light = new THREE.DirectionalLight(0xffffff, 1.8);
  light.position.set(0.5, 1.0, 1.5);
  camera.add(light); // the light moves with the eye: every side the user turns to is lit

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  const clip = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
  const parts = []; // {node, kind, base: Matrix4}
  let root = null;
  let home = null;

  function render() {
    renderer.render(scene, camera);
  }

  function resize() {
    const w = host.clientWidth;
    const h = host.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }

  const rz = new THREE.Matrix4();
  function setWormAngle(deg) {
    const phi1 = (deg * Math.PI) / 180;
    for (const p of parts) {
      const rate = p.kind === "worm" ? view.worm_rate : view.wheel_rate;
      rz.makeRotationZ(rate * phi1);
      p.node.matrix.multiplyMatrices(p.base, rz);
      p.node.matrixWorldNeedsUpdate = true;
    }
    document.getElementById("rw-angle-value").textContent = `${Number(deg).toFixed(1)} deg`;
    render();
  }

  function setSection(on, offset) {
    // keep what lies beyond the plane, n . p > offset in Sn (three.js keeps a plane's + side)
    const n = new THREE.Vector3(...view.section.normal);
    const world = root.matrixWorld;
    const normal = n.clone().transformDirection(world);
    const point = n.clone().multiplyScalar(offset).applyMatrix4(world);
    clip.setFromNormalAndCoplanarPoint(normal, point);
    for (const p of parts) {
      p.node.traverse((o) => {
        if (o.isMesh) {
          o.material.clippingPlanes = on ? [clip] : [];
          o.material.needsUpdate = true;
        }
      });
    }
    document.getElementById("rw-section-value").textContent = `${Number(offset).toFixed(2)} mm`;
    render();
  }

  // the camera on the side the plane cuts away, looking along the normal at the worm's axis:
  // the worm's section face-on, with the rollers standing in its grooves
  function faceSection(offset) {
    const world = root.matrixWorld;
    const n = new THREE.Vector3(...view.section.normal);
    const target = n.clone().multiplyScalar(offset).applyMatrix4(world);
    const worm = new THREE.Box3();
    for (const p of parts) if (p.kind === "worm") worm.expandByObject(p.node);
    const radius = worm.getBoundingSphere(new THREE.Sphere()).radius;
    const distance = (1.1 * radius) / Math.sin((camera.fov * Math.PI) / 360);
    camera.position.copy(target).addScaledVector(n.transformDirection(world), -distance);
    controls.target.copy(target);
    controls.update();
  }

  function frame() {
    const box = new THREE.Box3().setFromObject(root);
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const distance = sphere.radius / Math.sin((camera.fov * Math.PI) / 360);
    const dir = new THREE.Vector3(0.55, 0.45, 0.7).normalize();
    camera.position.copy(sphere.center).addScaledVector(dir, distance * 0.85);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    controls.target.copy(sphere.center);
    controls.update();
    home = { position: camera.position.clone(), target: controls.target.clone() };
  }

  const loader = new GLTFLoader();
  loader.parse(
    decodeBase64(document.getElementById("rw-model").textContent),
    "",
    (gltf) => {
      root = gltf.scene.getObjectByName(view.root) || gltf.scene;
      gltf.scene.traverse((o) => {
        if (o.isMesh) {
          // one material per part (its own clipping); Lambert shading: a fraction of the
          // physically based material's cost per pixel, which a software renderer feels
          o.material = new THREE.MeshLambertMaterial({
            color: o.material.color,
            side: THREE.DoubleSide, // a clipped part shows its inside
            flatShading: true, // the GLB holds no normals: each triangle's own
          });
        }
      });
      for (const node of root.children) {
        node.matrixAutoUpdate = false;
        node.updateMatrix();
        parts.push({ node, kind: kindOf(node.name), base: node.matrix.clone() });
      }
      scene.add(gltf.scene);
      scene.updateMatrixWorld(true);
      frame();
      resize();

      for (const box of document.querySelectorAll("input[data-kind]")) {
        box.addEventListener("change", () => {
          for (const p of parts) if (p.kind === box.dataset.kind) p.node.visible = box.checked;
          render();
        });
      }
      const angle = document.getElementById("rw-angle");
      angle.addEventListener("input", () => setWormAngle(Number(angle.value)));
      const section = document.getElementById("rw-section");
      const offset = document.getElementById("rw-section-offset");
      const cut = () => setSection(section.checked, Number(offset.value));
      section.addEventListener("change", () => {
        if (section.checked) faceSection(Number(offset.value)); // Home turns back
        cut();
      });
      offset.addEventListener("input", cut);
      document.getElementById("rw-home").addEventListener("click", () => {
        camera.position.copy(home.position);
        controls.target.copy(home.target);
        controls.update();
      });
      let playing = null;
      const play = document.getElementById("rw-play");
      play.addEventListener("click", () => {
        if (playing !== null) {
          cancelAnimationFrame(playing);
          playing = null;
          play.textContent = "Turn";
          return;
        }
        play.textContent = "Stop";
        let last = performance.now();
        const step = (now) => {
          angle.value = (Number(angle.value) + ((now - last) / 1000) * 30) % 360; // 30 deg/s
          last = now;
          setWormAngle(Number(angle.value));
          playing = requestAnimationFrame(step);
        };
        playing = requestAnimationFrame(step);
      });
      controls.addEventListener("change", render);
      window.addEventListener("resize", resize);
      setWormAngle(Number(angle.value));
      cut();
      window.rollerworm = { setWormAngle, setSection, faceSection, render, parts };
      document.body.dataset.viewReady = "yes";
    },
    (error) => {
      host.textContent = `The 3D model could not be read: ${error}`;
      console.error(error);
      document.body.dataset.viewReady = "error";
    },
  );
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
