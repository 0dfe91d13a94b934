//! A results folder written under the results policy (docs/outputs.md).
//!
//! - `--out` may be a new folder, an empty one, or an earlier towline result (recognised by its
//!   [marker](super::marker)); a folder holding anything else is refused unless `force`, and
//!   even then only towline's own entries are ever replaced: files of others in the folder
//!   survive every run, and a run that would write over one of them is refused.
//! - A file where a folder is wanted is always refused.
//! - The results are written into a uniquely named staging folder beside the target
//!   ([`super::temporary`]) created before any work starts, so a path that cannot be written is
//!   known at once. A new target appears by one rename; into an existing folder the entries are
//!   moved one rename each, with the marker saying "committing" meanwhile.
//! - A failed run never replaces a complete result: its partial results go to the sibling
//!   folder `<name>.partial` (or `<name>.partial-2`, … if that one is someone else's).
//! - Staging folders of towline processes that died are removed (and reported) by the next
//!   process that writes into the same place; a live one writing there makes this one refuse.

use super::marker::{listing, Marker, ResultState, MARKER};
use super::output_file::{split, write_atomic_with};
use super::temporary::{self, clean_stale, remove_any, temp_name, TempKind};
use crate::error::OutputError;
use std::collections::BTreeSet;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// A results folder being written.
#[derive(Debug)]
pub struct ResultsDir {
    shown: PathBuf,
    target: PathBuf,
    staging: PathBuf,
    command: String,
    force: bool,
    notes: Vec<String>,
    done: bool,
}

/// Where the results went.
#[derive(Debug, Clone, PartialEq)]
pub struct Committed {
    /// The results folder, as the user would write it.
    pub dir: PathBuf,
    /// For partial results sent aside: the folder whose complete results were kept.
    pub kept: Option<PathBuf>,
}

fn refused(path: &Path, reason: impl Into<String>) -> OutputError {
    OutputError::Refused { path: path.to_path_buf(), reason: reason.into() }
}

fn shortlist(names: &BTreeSet<String>) -> String {
    let mut s: Vec<String> = names.iter().take(5).cloned().collect();
    if names.len() > 5 {
        s.push(format!("and {} more", names.len() - 5));
    }
    s.join(", ")
}

/// What is at a destination now.
enum Existing {
    /// Nothing.
    New,
    /// A folder: its marker, if it has one, and the entries towline did not write.
    Folder { marker: Option<Marker>, foreign: BTreeSet<String> },
}

fn inspect(real: &Path) -> io::Result<Existing> {
    match fs::symlink_metadata(real) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(Existing::New),
        Err(e) => Err(e),
        Ok(_) => {
            let marker = Marker::read(real);
            let mut foreign = listing(real)?;
            if let Some(m) = &marker {
                foreign.retain(|n| !m.entries.contains(n));
            }
            Ok(Existing::Folder { marker, foreign })
        }
    }
}

/// The absolute, symlink-free path of a results folder to be, creating its parent.
fn resolve(target: &Path) -> Result<PathBuf, OutputError> {
    match fs::metadata(target) {
        Ok(m) if m.is_dir() => fs::canonicalize(target).map_err(|source| OutputError::Unusable { path: target.to_path_buf(), source }),
        Ok(_) => Err(refused(target, "is a file, not a folder; towline writes results into a folder (choose another --out)")),
        Err(_) if fs::symlink_metadata(target).is_ok() => Err(refused(target, "is a broken symbolic link; choose another --out")),
        Err(_) => {
            let name = target.file_name().ok_or_else(|| refused(target, "names no folder"))?;
            let parent = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
            let unusable = |source| OutputError::Unusable { path: parent.to_path_buf(), source };
            fs::create_dir_all(parent).map_err(unusable)?;
            Ok(fs::canonicalize(parent).map_err(unusable)?.join(name))
        }
    }
}

impl ResultsDir {
    /// Checks `target` against the policy and creates the staging folder; nothing else is
    /// touched. `expected` lists the top-level entries the command will write, so that a
    /// collision with someone else's file is refused now rather than after the work.
    pub fn prepare(target: &Path, command: &str, expected: &[&str], force: bool) -> Result<Self, OutputError> {
        let real = resolve(target)?;
        let (parent, name) = split(&real).ok_or_else(|| refused(target, "cannot hold results (the file system's root)"))?;
        let mut notes = Vec::new();
        let cleanup = clean_stale(parent, Some(&name));
        notes.extend(cleanup.notes);
        if let Some(pid) = cleanup.busy {
            return Err(refused(
                target,
                format!("another towline process (pid {pid}) is writing results here; wait for it or choose another --out"),
            ));
        }
        match inspect(&real).map_err(|source| OutputError::Unusable { path: target.to_path_buf(), source })? {
            Existing::New => {}
            Existing::Folder { marker, foreign } => {
                notes.extend(clean_stale(&real, None).notes);
                if marker.is_none() && !foreign.is_empty() && !force {
                    return Err(refused(
                        target,
                        format!(
                            "holds files towline did not write ({}); results go into a new folder or an earlier towline result. Choose another --out, or give --force to write beside them (towline then replaces only its own files)",
                            shortlist(&foreign)
                        ),
                    ));
                }
                let clash: BTreeSet<String> = expected.iter().filter(|e| foreign.contains(**e)).map(|e| e.to_string()).collect();
                if !clash.is_empty() {
                    return Err(refused(
                        target,
                        format!(
                            "holds {} of its own, which towline would have to replace; move it away or choose another --out",
                            shortlist(&clash)
                        ),
                    ));
                }
            }
        }
        let staging = parent.join(temp_name(&name, TempKind::Staging));
        fs::create_dir(&staging).map_err(|source| OutputError::Unusable { path: target.to_path_buf(), source })?;
        temporary::register(&staging);
        Ok(Self { shown: target.to_path_buf(), target: real, staging, command: command.to_string(), force, notes, done: false })
    }

    /// Notes on what was cleaned up (temporaries of killed processes), for the user.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The staging folder: where the results are written until [`ResultsDir::commit`].
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// The path of `rel` inside the staging folder.
    pub fn path(&self, rel: &str) -> PathBuf {
        self.staging.join(rel)
    }

    /// Writes a whole file at `rel` inside the staging folder (parents created).
    pub fn write(&self, rel: &str, contents: &[u8]) -> Result<(), OutputError> {
        let path = self.path(rel);
        let io = |source| OutputError::Io { path: self.shown.join(rel), action: "write", source };
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).map_err(io)?;
        }
        fs::write(&path, contents).map_err(io)
    }

    /// Puts the staged results in place: into the target, or for `Partial` results when the
    /// target holds complete ones, into the `<name>.partial` sibling.
    pub fn commit(mut self, state: ResultState) -> Result<Committed, OutputError> {
        let staging = self.staging.clone();
        let result = temporary::exclusive(|live| {
            let result = self.commit_locked(state);
            temporary::forget(live, &staging);
            result
        });
        self.done = true;
        // Results that could not be put in place are kept where they are, and the error says where.
        result.map_err(|e| OutputError::NotCommitted { path: self.shown.clone(), staged: staging, reason: e.to_string() })
    }

    fn commit_locked(&self, state: ResultState) -> Result<Committed, OutputError> {
        fn io(path: &Path, action: &'static str) -> impl FnOnce(io::Error) -> OutputError {
            let path = path.to_path_buf();
            move |source| OutputError::Io { path, action, source }
        }
        let existing = inspect(&self.target).map_err(io(&self.shown, "read"))?;
        let complete_here = matches!(&existing, Existing::Folder { marker: Some(m), .. } if m.state == ResultState::Complete);
        let (dest, shown, kept) = if state == ResultState::Partial && complete_here {
            let (dest, shown) = self.partial_sibling()?;
            (dest, shown, Some(self.shown.clone()))
        } else {
            (self.target.clone(), self.shown.clone(), None)
        };
        let new = listing(&self.staging).map_err(io(&shown, "list the staged results"))?;
        match inspect(&dest).map_err(io(&shown, "read"))? {
            Existing::New => {
                let marker = Marker::new(&self.command, state, new);
                fs::write(self.staging.join(MARKER), marker.to_json()).map_err(io(&shown, "write the marker"))?;
                fs::rename(&self.staging, &dest).map_err(io(&shown, "rename the staged results into place"))?;
            }
            Existing::Folder { marker, foreign } => {
                if marker.is_none() && !foreign.is_empty() && !self.force && kept.is_none() {
                    return Err(refused(&shown, format!("now holds files towline did not write ({})", shortlist(&foreign))));
                }
                let clash: BTreeSet<String> = new.intersection(&foreign).cloned().collect();
                if !clash.is_empty() {
                    return Err(refused(&shown, format!("now holds {} of its own; nothing was replaced", shortlist(&clash))));
                }
                let old = marker.map(|m| m.entries).unwrap_or_default();
                let union = old.union(&new).cloned().collect();
                let marker_path = dest.join(MARKER);
                write_atomic_with(&marker_path, Marker::new(&self.command, ResultState::Committing, union).to_json().as_bytes(), false)
                    .map_err(io(&shown, "write the marker"))?;
                for name in &new {
                    move_in(&self.staging.join(name), &dest, name).map_err(io(&shown.join(name), "move into place"))?;
                }
                for name in old.difference(&new) {
                    remove_any(&dest.join(name)).map_err(io(&shown.join(name), "remove the earlier result's"))?;
                }
                write_atomic_with(&marker_path, Marker::new(&self.command, state, new).to_json().as_bytes(), false)
                    .map_err(io(&shown, "write the marker"))?;
                remove_any(&self.staging).map_err(io(&shown, "remove the staging folder"))?;
            }
        }
        Ok(Committed { dir: shown, kept })
    }

    /// `<name>.partial`, or the first `<name>.partial-<k>` that is new or towline's.
    fn partial_sibling(&self) -> Result<(PathBuf, PathBuf), OutputError> {
        let (parent, name) = split(&self.target).ok_or_else(|| refused(&self.shown, "has no parent"))?;
        let shown_parent = self.shown.parent().map(Path::to_path_buf).unwrap_or_default();
        for k in 1..=100 {
            let sibling = if k == 1 { format!("{name}.partial") } else { format!("{name}.partial-{k}") };
            let dest = parent.join(&sibling);
            let usable = match fs::metadata(&dest) {
                Err(_) => fs::symlink_metadata(&dest).is_err(),
                Ok(m) => m.is_dir() && Marker::read(&dest).is_some(),
            };
            if usable {
                return Ok((dest, shown_parent.join(sibling)));
            }
        }
        Err(refused(&self.shown, "holds complete results, and no free <name>.partial folder beside it was found for the partial ones"))
    }
}

/// Renames `src` to `dir/name`: a file over a file in one rename; a folder (or over a folder)
/// by moving the old one aside first.
fn move_in(src: &Path, dir: &Path, name: &str) -> io::Result<()> {
    let dst = dir.join(name);
    match fs::symlink_metadata(&dst) {
        Ok(m) if m.is_dir() || src.is_dir() => {
            let aside = dir.join(temp_name(name, TempKind::Old));
            fs::rename(&dst, &aside)?;
            fs::rename(src, &dst)?;
            remove_any(&aside)
        }
        _ => fs::rename(src, &dst),
    }
}

impl Drop for ResultsDir {
    fn drop(&mut self) {
        if !self.done {
            let _ = remove_any(&self.staging);
            temporary::unregister(&self.staging);
        }
    }
}

/// Marks folder `dir` (a nested result, e.g. one tow point's run inside a sweep's staging
/// folder) as towline's, listing its entries.
pub fn mark_folder(dir: &Path, command: &str, state: ResultState) -> io::Result<()> {
    let marker = Marker::new(command, state, listing(dir)?);
    fs::write(dir.join(MARKER), marker.to_json())
}
