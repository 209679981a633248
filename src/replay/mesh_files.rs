//! The meshes a robot's visuals name, and where they are: `package://PKG/...` in a
//! folder named PKG above the URDF, or in `DIR/PKG` for a search folder DIR (given, or
//! of `ROS_PACKAGE_PATH`); `file://` and absolute paths as they are; a relative path
//! beside the URDF, or in a search folder.

use crate::xml_tree::parse_xml;
use std::path::{Path, PathBuf};

/// The `filename` of every `<visual>`'s `<mesh>`, each once, in document order.
pub fn visual_meshes(urdf_text: &str) -> Result<Vec<String>, String> {
    let root = parse_xml(urdf_text, "the URDF")?;
    let mut names: Vec<String> = Vec::new();
    for link in root.children_named("link") {
        for visual in link.children_named("visual") {
            let meshes = visual
                .children_named("geometry")
                .flat_map(|g| g.children_named("mesh"));
            for mesh in meshes {
                if let Some(name) = mesh.attribute("filename")
                    && !names.iter().any(|n| n == name)
                {
                    names.push(name.to_owned());
                }
            }
        }
    }
    Ok(names)
}

/// The search folders: `given`, then those of `ROS_PACKAGE_PATH`.
pub fn search_folders(given: &[PathBuf]) -> Vec<PathBuf> {
    let mut folders = given.to_vec();
    if let Some(path) = std::env::var_os("ROS_PACKAGE_PATH") {
        folders.extend(std::env::split_paths(&path).filter(|p| !p.as_os_str().is_empty()));
    }
    folders
}

/// The file of mesh `filename` of a URDF in folder `urdf_folder` (None: the URDF is
/// not a file), or None when no candidate exists.
pub fn resolve(filename: &str, urdf_folder: Option<&Path>, search: &[PathBuf]) -> Option<PathBuf> {
    candidates(filename, urdf_folder, search)
        .into_iter()
        .find(|p| p.is_file())
}

fn candidates(filename: &str, urdf_folder: Option<&Path>, search: &[PathBuf]) -> Vec<PathBuf> {
    if let Some(rest) = filename.strip_prefix("package://") {
        let (package, inside) = rest.split_once('/').unwrap_or((rest, ""));
        let above = urdf_folder
            .into_iter()
            .flat_map(Path::ancestors)
            .filter(|a| a.file_name().is_some_and(|n| n == package))
            .map(|a| a.join(inside));
        let searched = search.iter().flat_map(|dir| {
            let own = dir
                .file_name()
                .is_some_and(|n| n == package)
                .then(|| dir.join(inside));
            own.into_iter().chain([dir.join(package).join(inside)])
        });
        return above.chain(searched).collect();
    }
    let path = Path::new(filename.strip_prefix("file://").unwrap_or(filename));
    if path.is_absolute() {
        return vec![path.to_owned()];
    }
    urdf_folder
        .into_iter()
        .chain(search.iter().map(PathBuf::as_path))
        .map(|dir| dir.join(path))
        .collect()
}
