//! The resources folder as FMI 2.0 names it.

use std::path::PathBuf;

/// The folder named by `fmuResourceLocation`, a percent-encoded `file:` URI
/// (`file:///a%20b/resources`, `file:/a/resources`, with or without a trailing slash).
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let url = url::Url::parse(uri).map_err(|e| format!("fmuResourceLocation '{uri}' is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("fmuResourceLocation '{uri}' is not a file: URI"));
    }
    url.to_file_path()
        .map_err(|()| format!("fmuResourceLocation '{uri}' does not name a local folder"))
}
