//! Reading an .fmu back: its archive entries and modelDescription.xml as a tree.

use crate::xml_tree::{Element, parse_xml};
use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;

/// Every file in the archive, by path.
pub struct FmuArchive {
    pub files: BTreeMap<String, Vec<u8>>,
}

impl FmuArchive {
    pub fn open(path: &Path) -> Result<Self, String> {
        let file = std::fs::File::open(path).map_err(|e| format!("{}: cannot open: {e}", path.display()))?;
        let mut zip =
            zip::ZipArchive::new(file).map_err(|e| format!("{}: not a zip archive: {e}", path.display()))?;
        let mut files = BTreeMap::new();
        for k in 0..zip.len() {
            let mut entry = zip
                .by_index(k)
                .map_err(|e| format!("{}: corrupt entry: {e}", path.display()))?;
            if entry.is_dir() {
                continue;
            }
            let name = entry
                .name()
                .map_err(|e| format!("{}: corrupt entry name: {e}", path.display()))?
                .into_owned();
            let mut bytes = Vec::new();
            entry
                .read_to_end(&mut bytes)
                .map_err(|e| format!("{}: cannot read {name}: {e}", path.display()))?;
            files.insert(name, bytes);
        }
        Ok(FmuArchive { files })
    }

    pub fn text(&self, name: &str) -> Result<&str, String> {
        let bytes = self
            .files
            .get(name)
            .ok_or_else(|| format!("the archive has no {name}"))?;
        std::str::from_utf8(bytes).map_err(|_| format!("{name} is not UTF-8 text"))
    }

    pub fn model_description(&self) -> Result<Element, String> {
        parse_xml(self.text("modelDescription.xml")?, "modelDescription.xml")
    }
}
