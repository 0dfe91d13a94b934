//! towline's temporary names, how to tell whose they are, and the clean-up of those left by
//! processes that died (docs/outputs.md, "Temporary names").
//!
//! Every temporary towline makes lives next to what it stands in for and is named
//! `.<name>.towline-<pid>-<nonce>.<kind>`: `<name>` the file or folder it will become, `<pid>`
//! the writing process, `<nonce>` eight hex digits that make the name unique, `<kind>` one of
//! `staging` (a results folder being written), `tmp` (a file being written) or `old` (a
//! previous result folder entry moved aside for one rename). No fixed name such as `x.tmp` is
//! ever used, so no user file can be taken for one of ours; and because the pid is in the name,
//! the next towline process into the same place knows which temporaries belong to the dead.

use std::collections::hash_map::RandomState;
use std::fs;
use std::hash::{BuildHasher, Hasher};
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// What a temporary is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TempKind {
    /// A results folder being written (`.staging`).
    Staging,
    /// A file being written (`.tmp`).
    File,
    /// A folder entry moved aside while its replacement is renamed in (`.old`).
    Old,
}

impl TempKind {
    fn suffix(self) -> &'static str {
        match self {
            TempKind::Staging => "staging",
            TempKind::File => "tmp",
            TempKind::Old => "old",
        }
    }

    fn from_suffix(s: &str) -> Option<Self> {
        match s {
            "staging" => Some(TempKind::Staging),
            "tmp" => Some(TempKind::File),
            "old" => Some(TempKind::Old),
            _ => None,
        }
    }
}

/// A temporary's name taken apart.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TempName {
    /// The name of what it stands in for.
    pub target: String,
    /// The process that made it.
    pub pid: u32,
    /// What it is.
    pub kind: TempKind,
}

impl TempName {
    /// Parses `.<name>.towline-<pid>-<nonce>.<kind>`; anything else is not ours.
    pub fn parse(file_name: &str) -> Option<Self> {
        let rest = file_name.strip_prefix('.')?;
        let (stem, suffix) = rest.rsplit_once('.')?;
        let kind = TempKind::from_suffix(suffix)?;
        let (target, tag) = stem.rsplit_once(".towline-")?;
        let (pid, nonce) = tag.split_once('-')?;
        let hex = nonce.len() == 8 && nonce.bytes().all(|b| b.is_ascii_hexdigit());
        if target.is_empty() || !hex {
            return None;
        }
        Some(Self { target: target.to_string(), pid: pid.parse().ok()?, kind })
    }
}

/// A fresh temporary name for `target` (a file name, not a path) of this process.
pub fn temp_name(target: &str, kind: TempKind) -> String {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let mut h = RandomState::new().build_hasher();
    h.write_u64(COUNTER.fetch_add(1, Ordering::Relaxed));
    h.write_u128(std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos()));
    format!(".{target}.towline-{}-{:08x}.{}", std::process::id(), h.finish() as u32, kind.suffix())
}

/// Whether process `pid` is running. Where the system offers no `/proc`, a temporary is taken
/// to be a dead process's once it is a day old.
pub fn process_alive(pid: u32, path: &Path) -> bool {
    if pid == std::process::id() {
        return true;
    }
    let proc = Path::new("/proc");
    if proc.join("self").exists() {
        return proc.join(pid.to_string()).exists();
    }
    let age = fs::symlink_metadata(path).and_then(|m| m.modified()).ok().and_then(|t| t.elapsed().ok());
    age.is_none_or(|a| a.as_secs() < 86_400)
}

/// What [`clean_stale`] found.
#[derive(Debug, Default)]
pub struct Cleanup {
    /// One line per temporary removed or restored, for the user.
    pub notes: Vec<String>,
    /// A live towline process writing the same target, if any.
    pub busy: Option<u32>,
}

/// Removes, in folder `dir`, the temporaries of dead towline processes that stand in for
/// `target` (or for any entry when `target` is None), restoring an `.old` entry whose
/// replacement never arrived. Reports each, and any live process found writing the same place.
pub fn clean_stale(dir: &Path, target: Option<&str>) -> Cleanup {
    let mut out = Cleanup::default();
    let Ok(entries) = fs::read_dir(dir) else { return out };
    for e in entries.flatten() {
        let file_name = e.file_name().to_string_lossy().into_owned();
        let Some(t) = TempName::parse(&file_name) else { continue };
        if target.is_some_and(|name| name != t.target) {
            continue;
        }
        let path = e.path();
        if process_alive(t.pid, &path) {
            if t.pid != std::process::id() && t.kind != TempKind::Old {
                out.busy = Some(t.pid);
            }
            continue;
        }
        let original = dir.join(&t.target);
        if t.kind == TempKind::Old && fs::symlink_metadata(&original).is_err() {
            if fs::rename(&path, &original).is_ok() {
                out.notes.push(format!(
                    "restored {} from {file_name}, where a towline process (pid {}) that was killed had moved it",
                    original.display(),
                    t.pid
                ));
            }
            continue;
        }
        if remove_any(&path).is_ok() {
            let what = match t.kind {
                TempKind::Staging => "the unfinished results",
                TempKind::File => "an unfinished file",
                TempKind::Old => "the previous copy",
            };
            out.notes.push(format!("removed {}, {what} of a towline process (pid {}) that was killed", path.display(), t.pid));
        }
    }
    out
}

/// Removes a file, a link or a whole folder.
pub fn remove_any(path: &Path) -> io::Result<()> {
    match fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() => fs::remove_dir_all(path),
        Ok(_) => fs::remove_file(path),
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
    }
}

/// Temporaries of this process that a signal handler should remove before the process exits.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn live() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Registers a temporary for [`remove_unfinished`].
pub(crate) fn register(path: &Path) {
    live().push(path.to_path_buf());
}

/// Forgets a temporary (it was committed or removed).
pub(crate) fn unregister(path: &Path) {
    forget(&mut live(), path);
}

/// Removes `path` from the registry `live` (inside [`exclusive`]).
pub(crate) fn forget(live: &mut Vec<PathBuf>, path: &Path) {
    live.retain(|p| p != path);
}

/// Runs `f` with the registry locked, so that a signal handler cannot remove temporaries while
/// a commit is moving them into place: [`remove_unfinished`] waits for it.
pub(crate) fn exclusive<T>(f: impl FnOnce(&mut Vec<PathBuf>) -> T) -> T {
    f(&mut live())
}

/// Removes every registered temporary of this process and returns their paths: what a handler
/// of SIGINT or SIGTERM calls before it exits, so an interrupted run leaves nothing behind. It
/// waits for a commit in progress to finish first.
pub fn remove_unfinished() -> Vec<PathBuf> {
    let removed: Vec<PathBuf> = live().drain(..).collect();
    for p in &removed {
        let _ = remove_any(p);
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_foreign_names_are_not_ours() {
        let n = temp_name("res", TempKind::Staging);
        let t = TempName::parse(&n).unwrap();
        assert_eq!((t.target.as_str(), t.pid, t.kind), ("res", std::process::id(), TempKind::Staging));
        let f = TempName::parse(&temp_name("a.b.csv", TempKind::File)).unwrap();
        assert_eq!(f.target, "a.b.csv");
        for foreign in
            [".res.old", "notes.tmp", ".res.partial-12", ".x.towline-12-zz.tmp", ".x.towline-12-abcd.tmp", "x.towline-1-0000abcd.tmp"]
        {
            assert_eq!(TempName::parse(foreign), None, "{foreign}");
        }
    }
}
