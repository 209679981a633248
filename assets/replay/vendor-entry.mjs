// The entry of vendor.js (scripts/vendor-replay): the libraries the replay page uses, as globals,
// because the page is one file of classic scripts (no module imports work from file://).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { toCreasedNormals } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import URDFLoader from 'urdf-loader';

window.THREE = THREE;
window.OrbitControls = OrbitControls;
window.toCreasedNormals = toCreasedNormals;
window.URDFLoader = URDFLoader;
