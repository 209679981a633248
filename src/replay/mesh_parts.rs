//! A mesh file as the page draws it: its parts (one per material) as indexed triangles
//! in the file's frame and metres, read with mesh-loader (COLLADA's node transforms and
//! unit applied, its up_axis ignored, as ROS viewers do), welded, and simplified with
//! meshoptimizer when the robot's meshes exceed the page's budget.

use base64::Engine;
use base64::engine::general_purpose::STANDARD;
use serde::Serialize;
use std::path::Path;

/// The triangles a page holds at most over all its meshes (a few MB of page, drawn
/// smoothly by a laptop's browser); beyond it every mesh is simplified in proportion.
pub const TRIANGLE_BUDGET: usize = 150_000;

/// One part of a mesh: welded vertices and triangles, and its colour if the file has one.
#[derive(Clone, Debug)]
pub struct MeshPart {
    pub positions: Vec<[f32; 3]>,
    pub indices: Vec<u32>,
    pub color: Option<[f32; 3]>,
}

impl MeshPart {
    pub fn triangles(&self) -> usize {
        self.indices.len() / 3
    }
}

/// The parts of mesh file `path`.
pub fn load_parts(path: &Path) -> Result<Vec<MeshPart>, String> {
    let scene = mesh_loader::Loader::default()
        .load(path)
        .map_err(|e| format!("{}: cannot read the mesh: {e}", path.display()))?;
    let colors = |k: usize| {
        scene
            .materials
            .get(k)
            .and_then(|m| m.color.diffuse)
            .map(|[r, g, b, _]| [r, g, b])
    };
    let parts: Vec<MeshPart> = scene
        .meshes
        .iter()
        .enumerate()
        .filter(|(_, mesh)| !mesh.faces.is_empty())
        .map(|(k, mesh)| welded(&mesh.vertices, mesh.faces.as_flattened(), colors(k)))
        .collect();
    if parts.is_empty() {
        return Err(format!("{}: the mesh has no triangles", path.display()));
    }
    Ok(parts)
}

/// The part with each position once (files repeat a vertex per face and normal).
fn welded(positions: &[[f32; 3]], indices: &[u32], color: Option<[f32; 3]>) -> MeshPart {
    let (count, remap) = meshopt::generate_vertex_remap(positions, Some(indices));
    MeshPart {
        positions: meshopt::remap_vertex_buffer(positions, count, &remap),
        indices: meshopt::remap_index_buffer(Some(indices), count, &remap),
        color,
    }
}

/// Simplifies every part by the same ratio so that all hold at most `budget` triangles;
/// returns the triangles before and after, if it simplified.
pub fn fit_budget(parts: &mut [&mut MeshPart], budget: usize) -> Option<(usize, usize)> {
    let total: usize = parts.iter().map(|p| p.triangles()).sum();
    if total <= budget {
        return None;
    }
    let ratio = budget as f64 / total as f64;
    for part in parts.iter_mut() {
        let target = ((part.triangles() as f64 * ratio) as usize).max(1) * 3;
        let options = meshopt::SimplifyOptions::None;
        let mut indices =
            meshopt::simplify_decoder(&part.indices, &part.positions, target, 0.05, options, None);
        // Edge collapses stop at a mesh's topology; clustering reaches any target.
        if indices.len() > target + target / 4 {
            indices = meshopt::simplify_sloppy_decoder(&part.indices, &part.positions, target, 1.0, None);
        }
        part.positions = meshopt::optimize_vertex_fetch(&mut indices, &part.positions);
        part.indices = indices;
    }
    Some((total, parts.iter().map(|p| p.triangles()).sum()))
}

/// A part as the page's payload has it: little-endian arrays in base64.
#[derive(Serialize)]
pub struct EncodedPart {
    positions: String,
    indices: String,
    color: Option<[f32; 3]>,
}

impl From<&MeshPart> for EncodedPart {
    fn from(part: &MeshPart) -> EncodedPart {
        let positions: Vec<u8> = part
            .positions
            .as_flattened()
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        let indices: Vec<u8> = part.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        EncodedPart {
            positions: STANDARD.encode(positions),
            indices: STANDARD.encode(indices),
            color: part.color,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sphere of `rings` x `segments` quads, welded.
    fn sphere(rings: u32, segments: u32) -> MeshPart {
        let mut positions = Vec::new();
        for r in 0..=rings {
            let theta = std::f32::consts::PI * r as f32 / rings as f32;
            for s in 0..segments {
                let phi = 2.0 * std::f32::consts::PI * s as f32 / segments as f32;
                positions.push([theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()]);
            }
        }
        let mut indices = Vec::new();
        for r in 0..rings {
            for s in 0..segments {
                let (a, b) = (r * segments + s, r * segments + (s + 1) % segments);
                let (c, d) = (a + segments, b + segments);
                indices.extend([a, c, b, b, c, d]);
            }
        }
        welded(&positions, &indices, None)
    }

    #[test]
    fn meshes_over_the_budget_are_simplified_in_proportion_and_stay_in_place() {
        let (mut big, mut small) = (sphere(100, 200), sphere(20, 40));
        let before = (big.triangles(), small.triangles());
        let simplified = fit_budget(&mut [&mut big, &mut small], 4_000).expect("over the budget");
        assert_eq!(simplified.0, before.0 + before.1);
        assert!(simplified.1 <= 5_000, "{simplified:?}");
        assert!(
            big.triangles() > 4 * small.triangles(),
            "in proportion: {} and {}",
            big.triangles(),
            small.triangles()
        );
        for p in big.positions.iter().chain(&small.positions) {
            let radius = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            assert!(
                (radius - 1.0).abs() < 1e-6,
                "a kept vertex moved: radius {radius}"
            );
        }
        assert!(big.indices.iter().all(|&i| (i as usize) < big.positions.len()));
        assert_eq!(
            fit_budget(&mut [&mut big], 1_000_000),
            None,
            "under the budget: untouched"
        );
    }
}
