//! Archives (.ssp, .fmu) unpacked once per content. A study starts many robofmu processes on
//! one system, and each used to unzip its .ssp and every FMU again; here an archive is
//! unpacked into a folder named by the SHA-256 of its bytes, in a cache folder that
//! concurrent processes share. A process unpacks into a private folder beside the entries
//! and renames it into place, which is atomic: others see a whole entry or none, and when
//! two race, the first rename wins and the other's copy is deleted.
//!
//! The cache is `$ROBOFMU_CACHE` (`off`: none), else `$XDG_CACHE_HOME/robofmu`, else
//! `~/.cache/robofmu`.
//! An entry's modification time is its last use. When a new entry is written, the entries
//! unused for 30 days or beyond the 64 most recently used are deleted, and so are private
//! folders left by a process that died a day ago.
//! Where no cache folder can be made, an archive is unpacked privately and deleted after use.

use crate::contract::sha256_hex;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};
use tempfile::TempDir;

/// The environment variable that moves the cache folder.
const CACHE_VARIABLE: &str = "ROBOFMU_CACHE";

/// The layout of an entry; a new layout gets new names, so old processes keep theirs.
const ENTRY_PREFIX: &str = "v1-";
const UNUSED_ENTRY_AGE: Duration = Duration::from_secs(30 * 24 * 3600);
/// About ten systems of robofmu's (an .ssp and its FMUs each), a few hundred MB.
const MAX_ENTRIES: usize = 64;
const ABANDONED_PRIVATE_AGE: Duration = Duration::from_secs(24 * 3600);

/// Where an archive's files are.
pub enum Unpacked {
    /// An entry of the shared cache, never deleted by the process that uses it.
    Shared(PathBuf),
    /// This process's own copy, deleted when dropped.
    Private(TempDir),
}

impl Unpacked {
    pub fn path(&self) -> &Path {
        match self {
            Unpacked::Shared(path) => path,
            Unpacked::Private(dir) => dir.path(),
        }
    }

    /// A folder that the `fmi` crate may own and delete (its import takes a `TempDir`):
    /// the private copy itself, or for a shared entry a new folder of links to the entry's
    /// files. With `own_binaries` the binaries are copied instead of linked, so that the
    /// library is loaded anew rather than shared with another component of the same FMU.
    pub fn into_import_folder(self, own_binaries: bool, at: &str) -> Result<TempDir, String> {
        let entry = match self {
            Unpacked::Private(dir) => return Ok(dir),
            Unpacked::Shared(entry) => entry,
        };
        let parent = entry.parent().unwrap_or(Path::new("."));
        let view = private_folder(parent, ".view-")?;
        let linked =
            |e: std::io::Error| format!("{at}: cannot link the unpacked FMU {}: {e}", entry.display());
        for file in std::fs::read_dir(&entry).map_err(linked)? {
            let file = file.map_err(linked)?;
            let target = view.path().join(file.file_name());
            if own_binaries && file.file_name() == "binaries" {
                copy_tree(&file.path(), &target).map_err(linked)?;
            } else {
                link(&file.path(), &target).map_err(linked)?;
            }
        }
        Ok(view)
    }
}

/// `archive` unpacked (`at` names it in messages).
pub fn unpack(archive: &Path, at: &str) -> Result<Unpacked, String> {
    unpack_in(cache_folder(), archive, at)
}

fn unpack_in(cache: Option<PathBuf>, archive: &Path, at: &str) -> Result<Unpacked, String> {
    let Some(cache) = cache else {
        return unpack_privately(archive, at);
    };
    let hash = content_hash(archive).map_err(|e| format!("{at}: cannot read: {e}"))?;
    let entry = cache.join(format!("{ENTRY_PREFIX}{hash}"));
    if entry.is_dir() {
        mark_used(&entry);
        return Ok(Unpacked::Shared(entry));
    }
    let fresh = match private_folder(&cache, ".unpack-") {
        Ok(fresh) => fresh,
        Err(_) => return unpack_privately(archive, at),
    };
    extract(archive, fresh.path(), at)?;
    // Another process may have renamed its copy into place first: then its entry is used and
    // ours deleted with `fresh`.
    if std::fs::rename(fresh.path(), &entry).is_ok() {
        let _ = fresh.keep();
        prune(&cache, &entry);
    } else if !entry.is_dir() {
        return Ok(Unpacked::Private(fresh));
    }
    Ok(Unpacked::Shared(entry))
}

fn unpack_privately(archive: &Path, at: &str) -> Result<Unpacked, String> {
    let dir = tempfile::Builder::new()
        .prefix("robofmu-unpacked")
        .tempdir()
        .map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    extract(archive, dir.path(), at)?;
    Ok(Unpacked::Private(dir))
}

fn extract(archive: &Path, into: &Path, at: &str) -> Result<(), String> {
    let file = std::fs::File::open(archive).map_err(|e| format!("{at}: cannot open: {e}"))?;
    zip::ZipArchive::new(file)
        .and_then(|mut zip| zip.extract(into))
        .map_err(|e| format!("{at}: cannot extract: {e}"))
}

/// The cache folder, made if need be; None where it is turned off or cannot be made.
fn cache_folder() -> Option<PathBuf> {
    let from = |variable: &str| {
        std::env::var_os(variable)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    if std::env::var_os(CACHE_VARIABLE).is_some_and(|v| v == "off") {
        return None;
    }
    let folder = from(CACHE_VARIABLE)
        .or_else(|| from("XDG_CACHE_HOME").map(|c| c.join("robofmu")))
        .or_else(|| from("HOME").map(|h| h.join(".cache").join("robofmu")))?;
    std::fs::create_dir_all(&folder).ok()?;
    Some(folder)
}

fn content_hash(archive: &Path) -> std::io::Result<String> {
    Ok(sha256_hex(&std::fs::read(archive)?))
}

fn private_folder(parent: &Path, prefix: &str) -> Result<TempDir, String> {
    tempfile::Builder::new()
        .prefix(prefix)
        .tempdir_in(parent)
        .map_err(|e| format!("cannot create a folder in {}: {e}", parent.display()))
}

/// Records a use of `entry`, which keeps it from being pruned.
fn mark_used(entry: &Path) {
    if let Ok(folder) = std::fs::File::open(entry) {
        let _ = folder.set_modified(SystemTime::now());
    }
}

/// Deletes the entries unused for long or beyond the most recently used [`MAX_ENTRIES`], and the
/// private folders of processes long gone.
fn prune(cache: &Path, keep: &Path) {
    let now = SystemTime::now();
    let mut entries = Vec::new();
    for file in std::fs::read_dir(cache).into_iter().flatten().flatten() {
        let name = file.file_name().to_string_lossy().into_owned();
        let unused = file
            .metadata()
            .and_then(|m| m.modified())
            .ok()
            .and_then(|modified| now.duration_since(modified).ok())
            .unwrap_or_default();
        let path = file.path();
        if name.starts_with(ENTRY_PREFIX) && path != keep {
            entries.push((unused, path));
        } else if (name.starts_with(".unpack-") || name.starts_with(".view-"))
            && unused > ABANDONED_PRIVATE_AGE
        {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
    entries.sort();
    for (k, (unused, path)) in entries.iter().enumerate() {
        // `keep` is one of the most recent.
        if k + 1 >= MAX_ENTRIES || *unused > UNUSED_ENTRY_AGE {
            let _ = std::fs::remove_dir_all(path);
        }
    }
}

#[cfg(unix)]
fn link(original: &Path, link: &Path) -> std::io::Result<()> {
    std::os::unix::fs::symlink(original, link)
}

#[cfg(not(unix))]
fn link(original: &Path, link: &Path) -> std::io::Result<()> {
    if original.is_dir() {
        copy_tree(original, link)
    } else {
        std::fs::copy(original, link).map(|_| ())
    }
}

fn copy_tree(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for file in std::fs::read_dir(from)? {
        let file = file?;
        let target = to.join(file.file_name());
        if file.file_type()?.is_dir() {
            copy_tree(&file.path(), &target)?;
        } else {
            std::fs::copy(file.path(), target)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn archive(dir: &Path, text: &str) -> PathBuf {
        let path = dir.join("a.zip");
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        zip.start_file("binaries/lib.so", zip::write::SimpleFileOptions::default())
            .unwrap();
        std::io::Write::write_all(&mut zip, text.as_bytes()).unwrap();
        zip.finish().unwrap();
        path
    }

    #[test]
    fn an_archive_is_unpacked_once_per_content_and_viewed_through_links() {
        let dir = tempfile::tempdir().unwrap();
        let cache = dir.path().join("cache");
        std::fs::create_dir(&cache).unwrap();
        let unpacked = |text| unpack_in(Some(cache.clone()), &archive(dir.path(), text), "a.zip").unwrap();
        let (first, again, other) = (unpacked("one"), unpacked("one"), unpacked("two"));
        assert!(matches!(first, Unpacked::Shared(_)));
        assert_eq!(first.path(), again.path());
        assert_ne!(first.path(), other.path());
        assert_eq!(std::fs::read_dir(&cache).unwrap().count(), 2);

        let entry = first.path().to_owned();
        let linked = again.into_import_folder(false, "a.zip").unwrap();
        let library = linked.path().join("binaries/lib.so");
        assert_eq!(std::fs::read_to_string(&library).unwrap(), "one");
        assert_eq!(
            std::fs::canonicalize(&library).unwrap(),
            std::fs::canonicalize(entry.join("binaries/lib.so")).unwrap()
        );
        let owned = first.into_import_folder(true, "a.zip").unwrap();
        let copy = owned.path().join("binaries/lib.so");
        assert!(!std::fs::symlink_metadata(&copy).unwrap().file_type().is_symlink());
        drop((linked, owned));
        assert!(
            entry.join("binaries/lib.so").is_file(),
            "dropping a view keeps the entry"
        );
    }

    #[test]
    fn a_new_entry_prunes_the_least_recently_used_and_the_abandoned() {
        let dir = tempfile::tempdir().unwrap();
        let cache = dir.path().join("cache");
        let aged = |name: &str, hours: u64| {
            let path = cache.join(name);
            std::fs::create_dir_all(&path).unwrap();
            let when = SystemTime::now() - Duration::from_secs(hours * 3600);
            std::fs::File::open(&path).unwrap().set_modified(when).unwrap();
        };
        for k in 0..MAX_ENTRIES + 5 {
            aged(&format!("{ENTRY_PREFIX}{k:03}"), 1 + k as u64);
        }
        aged(&format!("{ENTRY_PREFIX}ancient"), 24 * 31);
        aged(".unpack-dead", 25);
        aged(".view-live", 1);
        unpack_in(Some(cache.clone()), &archive(dir.path(), "new"), "a.zip").unwrap();
        let mut left: Vec<String> = std::fs::read_dir(&cache)
            .unwrap()
            .map(|f| f.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        assert_eq!(left.len(), MAX_ENTRIES + 1, "{left:?}");
        assert_eq!(left[0], ".view-live");
        let kept = &left[1..];
        assert!(
            kept.contains(&format!("{ENTRY_PREFIX}{:03}", MAX_ENTRIES - 2)),
            "{kept:?}"
        );
        assert!(
            !kept.contains(&format!("{ENTRY_PREFIX}{:03}", MAX_ENTRIES - 1)),
            "{kept:?}"
        );
        assert!(!kept.contains(&format!("{ENTRY_PREFIX}ancient")));
    }
}
