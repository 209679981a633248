//! The replay page: one HTML file holding three.js, urdf-loader and the viewer (bundled
//! in `assets/replay/`, with their licences) and the run's payload as JSON, so that it
//! opens from a file in any browser with no network and no server.

use super::mesh_parts::EncodedPart;
use serde::Serialize;
use std::collections::BTreeMap;

const TEMPLATE: &str = include_str!("../../assets/replay/template.html");
const VENDOR: &str = include_str!("../../assets/replay/vendor.js");
const VIEWER: &str = include_str!("../../assets/replay/viewer.js");
const LICENSES: &str = include_str!("../../assets/replay/LICENSES.txt");

/// A joint of the chain, as the page colours it near its limits.
#[derive(Serialize)]
pub struct JointInfo {
    pub name: String,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub tau_max: Option<f64>,
}

/// What the viewer reads (`assets/replay/viewer.js` documents each field).
#[derive(Serialize)]
pub struct Payload {
    pub format: u32,
    pub title: String,
    pub robot: String,
    pub urdf: String,
    pub base: String,
    pub tip: String,
    /// By the `filename` attribute of the URDF's `<mesh>`.
    pub meshes: BTreeMap<String, Vec<EncodedPart>>,
    pub joints: Vec<JointInfo>,
    pub time: Vec<f64>,
    /// Single precision: what WebGL draws with, and half the page.
    pub q: Vec<Vec<f32>>,
    pub tip_actual: Vec<[f32; 3]>,
    pub tip_desired: Option<Vec<[f32; 3]>>,
    pub tip_error: Option<Vec<f32>>,
    pub tau: Option<Vec<Vec<f32>>>,
    pub messages: Vec<String>,
}

/// The page of `payload`.
pub fn render(payload: &Payload) -> String {
    // `<` only occurs inside JSON strings, where \u003c is the same character: no `</script>`
    // or `<!--` can end the element early.
    let data = serde_json::to_string(payload)
        .expect("the payload serializes")
        .replace('<', "\\u003c");
    let mut page =
        String::with_capacity(TEMPLATE.len() + VENDOR.len() + VIEWER.len() + data.len() + LICENSES.len());
    let mut rest = TEMPLATE;
    for (placeholder, content) in [
        ("/*ROBOFMU_VENDOR*/", VENDOR),
        ("/*ROBOFMU_VIEWER*/", VIEWER),
        ("/*ROBOFMU_DATA*/", data.as_str()),
        ("<!--ROBOFMU_LICENSES-->", LICENSES),
    ] {
        let (before, after) = rest
            .split_once(placeholder)
            .expect("the template holds each placeholder once, in this order");
        page.push_str(before);
        page.push_str(content);
        rest = after;
    }
    page.push_str(rest);
    page
}
