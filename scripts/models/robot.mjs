// Robot made of primitives with a node hierarchy. Meshes are shared between nodes (joints, limbs,
// hands, feet, eyes), so node transforms do the placing. Faces +Z, stands on y = 0, about 2.4 tall.
// Two materials: painted panels (body, head, limbs, feet; textured, see robot-textures.mjs) and
// bare steel for the joints, neck, hands, eyes and antenna.
import { xf } from './mesh.mjs';
import { cylinder, roundedBox, uvSphere } from './primitives.mjs';
import { quatAxisAngle, quatMul } from './gltf.mjs';
import { robotTextures } from './robot-textures.mjs';

/** Cylinder hanging down from the node origin: y ∈ [−length, 0]. */
function limb(radius, length) {
  return cylinder({ radius, height: length, segments: 24 }).transformed(xf.translate([0, -length, 0]));
}

const deg = Math.PI / 180;
const X = [1, 0, 0], Z = [0, 0, 1];

export function robotModel() {
  const meshes = {
    body: roundedBox([0.7, 0.8, 0.42], { radius: 0.06 }),
    head: roundedBox([0.46, 0.38, 0.4], { radius: 0.1, bevelSegments: 5 }),
    neck: cylinder({ radius: 0.08, height: 0.14, segments: 24 }),
    joint: uvSphere({ radius: 0.085, segments: 24, rings: 12 }),
    upperArm: limb(0.06, 0.34),
    forearm: limb(0.055, 0.3),
    hand: uvSphere({ radius: 0.075, segments: 20, rings: 10 }),
    leg: limb(0.075, 0.36),
    foot: roundedBox([0.2, 0.1, 0.3], { radius: 0.03 }),
    eye: cylinder({ radius: 0.045, height: 0.03, segments: 20 }).transformed(xf.rotX(Math.PI / 2)),
    antenna: cylinder({ radius: 0.012, height: 0.18, segments: 12 }),
    antennaTip: uvSphere({ radius: 0.035, segments: 16, rings: 8 }),
  };

  const arm = (side) => ({
    name: `shoulder_${side < 0 ? 'R' : 'L'}`,
    mesh: 'joint',
    translation: [side * 0.44, 0.27, 0],
    rotation: quatAxisAngle(Z, side * 12 * deg),
    children: [{
      name: `upperArm_${side < 0 ? 'R' : 'L'}`,
      mesh: 'upperArm',
      children: [{
        name: `elbow_${side < 0 ? 'R' : 'L'}`,
        mesh: 'joint',
        translation: [0, -0.34, 0],
        rotation: quatAxisAngle(X, -25 * deg),
        children: [{
          name: `forearm_${side < 0 ? 'R' : 'L'}`,
          mesh: 'forearm',
          children: [{ name: `hand_${side < 0 ? 'R' : 'L'}`, mesh: 'hand', translation: [0, -0.33, 0] }],
        }],
      }],
    }],
  });

  const leg = (side) => ({
    name: `hip_${side < 0 ? 'R' : 'L'}`,
    mesh: 'joint',
    translation: [side * 0.18, -0.45, 0],
    children: [{
      name: `thigh_${side < 0 ? 'R' : 'L'}`,
      mesh: 'leg',
      children: [{
        name: `knee_${side < 0 ? 'R' : 'L'}`,
        mesh: 'joint',
        translation: [0, -0.39, 0],
        children: [{
          name: `shin_${side < 0 ? 'R' : 'L'}`,
          mesh: 'leg',
          children: [{ name: `foot_${side < 0 ? 'R' : 'L'}`, mesh: 'foot', translation: [0, -0.4, 0.05] }],
        }],
      }],
    }],
  });

  const root = {
    name: 'robot',
    children: [{
      name: 'torso',
      mesh: 'body',
      translation: [0, 1.29, 0],
      children: [
        {
          name: 'neck',
          mesh: 'neck',
          translation: [0, 0.38, 0],
          children: [{
            name: 'head',
            mesh: 'head',
            translation: [0, 0.33, 0],
            rotation: quatMul(quatAxisAngle([0, 1, 0], 15 * deg), quatAxisAngle(X, 5 * deg)),
            children: [
              { name: 'eye_R', mesh: 'eye', translation: [-0.1, 0.03, 0.19] },
              { name: 'eye_L', mesh: 'eye', translation: [0.1, 0.03, 0.19] },
              {
                name: 'antenna',
                mesh: 'antenna',
                translation: [0, 0.18, 0],
                children: [{ name: 'antennaTip', mesh: 'antennaTip', translation: [0, 0.2, 0] }],
              },
            ],
          }],
        },
        arm(-1), arm(1), leg(-1), leg(1),
      ],
    }],
  };
  const PAINTED = ['body', 'head', 'upperArm', 'forearm', 'leg', 'foot'];
  // The paint's normal map needs a tangent space (the validator warns without one).
  for (const k of PAINTED) meshes[k].computeTangents();
  const meshMaterials = Object.fromEntries(Object.keys(meshes).map((k) => [k, PAINTED.includes(k) ? 'robot_paint' : 'robot_steel']));
  const materials = {
    // Factors 1: the textures carry the colour, roughness and metalness.
    robot_paint: { name: 'robot_paint', baseColor: [1, 1, 1], metallic: 1, roughness: 1, textures: robotTextures() },
    robot_steel: { name: 'robot_steel', baseColor: [0.8, 0.8, 0.82], metallic: 1, roughness: 0.3 },
  };
  return { meshes, root, materials, meshMaterials };
}
