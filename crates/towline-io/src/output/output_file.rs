//! One output file written atomically under the results policy (docs/outputs.md): the
//! destination is checked before any work, the contents go to a uniquely named temporary next
//! to it, and one rename puts them in place. A failure or an interrupt leaves no temporary.

use super::temporary::{self, clean_stale, temp_name, TempKind};
use crate::error::OutputError;
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Recognises a file towline wrote from its first bytes (up to 512).
pub type Signature = fn(&[u8]) -> bool;

/// A prepared output file: its temporary exists, nothing else has been touched.
#[derive(Debug)]
pub struct OutputFile {
    shown: PathBuf,
    target: PathBuf,
    tmp: PathBuf,
    writer: BufWriter<fs::File>,
    committed: bool,
    notes: Vec<String>,
}

fn refused(path: &Path, reason: impl Into<String>) -> OutputError {
    OutputError::Refused { path: path.to_path_buf(), reason: reason.into() }
}

fn unusable(path: &Path) -> impl FnOnce(io::Error) -> OutputError + '_ {
    move |source| OutputError::Unusable { path: path.to_path_buf(), source }
}

fn head(path: &Path) -> Vec<u8> {
    let mut buf = Vec::new();
    if let Ok(f) = fs::File::open(path) {
        let _ = io::Read::read_to_end(&mut io::Read::take(f, 512), &mut buf);
    }
    buf
}

impl OutputFile {
    /// Checks `target` and creates its temporary. An existing file is replaced only when
    /// `is_ours` recognises it as towline's or with `force`; a folder, or one of `inputs`, is
    /// never replaced. Temporaries of killed towline processes for the same file are removed
    /// (see [`OutputFile::notes`]).
    pub fn prepare(target: &Path, force: bool, is_ours: Signature, inputs: &[(&str, &Path)]) -> Result<Self, OutputError> {
        let shown = target.to_path_buf();
        let real = match fs::metadata(target) {
            Ok(m) if m.is_dir() => {
                return Err(refused(target, "is a folder; give the name of a file to write"));
            }
            Ok(_) => {
                let real = fs::canonicalize(target).map_err(unusable(target))?;
                for (what, input) in inputs {
                    if fs::canonicalize(input).is_ok_and(|i| i == real) {
                        return Err(refused(target, format!("is also the input {what}; towline never writes over its input")));
                    }
                }
                if !force && !is_ours(&head(&real)) {
                    return Err(refused(
                        target,
                        "exists and was not written by towline; choose another name, or give --force to replace it",
                    ));
                }
                real
            }
            Err(_) => {
                let name = target.file_name().ok_or_else(|| refused(target, "names no file"))?;
                let parent = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
                fs::create_dir_all(parent).map_err(unusable(parent))?;
                fs::canonicalize(parent).map_err(unusable(parent))?.join(name)
            }
        };
        let (parent, name) = split(&real).ok_or_else(|| refused(target, "names no file"))?;
        let cleanup = clean_stale(parent, Some(&name));
        if let Some(pid) = cleanup.busy {
            return Err(refused(target, format!("another towline process (pid {pid}) is writing it; wait for it to finish")));
        }
        let tmp = parent.join(temp_name(&name, TempKind::File));
        let file = fs::OpenOptions::new().write(true).create_new(true).open(&tmp).map_err(unusable(target))?;
        temporary::register(&tmp);
        Ok(Self { shown, target: real, tmp, writer: BufWriter::new(file), committed: false, notes: cleanup.notes })
    }

    /// Notes on temporaries of killed processes that were cleaned up, for the user.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Where the contents go until [`OutputFile::commit`].
    pub fn writer(&mut self) -> &mut impl Write {
        &mut self.writer
    }

    /// Writes all of `bytes` and commits.
    pub fn write_and_commit(mut self, bytes: &[u8]) -> Result<PathBuf, OutputError> {
        let tmp = self.tmp.clone();
        self.writer().write_all(bytes).map_err(|source| OutputError::Io { path: tmp, action: "write", source })?;
        self.commit()
    }

    /// Renames the finished temporary onto the target; returns the target as given.
    pub fn commit(mut self) -> Result<PathBuf, OutputError> {
        let shown = self.shown.clone();
        let io = |action, source| OutputError::Io { path: shown.clone(), action, source };
        self.writer.flush().map_err(|e| io("write", e))?;
        temporary::exclusive(|live| {
            fs::rename(&self.tmp, &self.target)?;
            self.committed = true;
            temporary::forget(live, &self.tmp);
            Ok(())
        })
        .map_err(|e| io("rename the finished file into place", e))?;
        Ok(shown)
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_file(&self.tmp);
            temporary::unregister(&self.tmp);
        }
    }
}

/// A path's parent folder and file name.
pub(crate) fn split(path: &Path) -> Option<(&Path, String)> {
    Some((path.parent()?, path.file_name()?.to_string_lossy().into_owned()))
}

/// Writes `bytes` to `path` through a uniquely named temporary next to it and one rename, so
/// the file is either the old one or the whole new one (the project's one atomic-write
/// helper; the caller has already decided that `path` may be replaced).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomic_with(path, bytes, true)
}

/// [`write_atomic`]; `register` says whether a signal handler should see the temporary (not
/// from inside [`temporary::exclusive`], which holds the registry).
pub(crate) fn write_atomic_with(path: &Path, bytes: &[u8], register: bool) -> io::Result<()> {
    let (parent, name) = match split(path) {
        Some((p, n)) if !p.as_os_str().is_empty() => (p.to_path_buf(), n),
        Some((_, n)) => (PathBuf::from("."), n),
        None => return Err(io::Error::new(io::ErrorKind::InvalidInput, "names no file")),
    };
    fs::create_dir_all(&parent)?;
    let tmp = parent.join(temp_name(&name, TempKind::File));
    if register {
        temporary::register(&tmp);
    }
    let written = fs::write(&tmp, bytes).and_then(|()| {
        if register {
            temporary::exclusive(|live| {
                temporary::forget(live, &tmp);
                fs::rename(&tmp, path)
            })
        } else {
            fs::rename(&tmp, path)
        }
    });
    if written.is_err() {
        let _ = fs::remove_file(&tmp);
        temporary::unregister(&tmp);
    }
    written
}

/// Signature of the binary STL files towline writes (their 80-byte header starts `towline `).
pub fn towline_stl(head: &[u8]) -> bool {
    head.starts_with(b"towline ")
}

/// Signature of the VTK XML files towline writes (a `<!-- written by towline` comment near the top).
pub fn towline_vtk_xml(head: &[u8]) -> bool {
    head.windows(VTK_XML_MARK.len()).any(|w| w == VTK_XML_MARK.as_bytes())
}

/// The comment towline puts after the XML declaration of the VTK files it writes.
pub const VTK_XML_MARK: &str = "<!-- written by towline";

/// Signature of `towline flow sample` output (its exact header line).
pub fn towline_flow_sample(head: &[u8]) -> bool {
    head.starts_with(FLOW_SAMPLE_HEADER.as_bytes())
}

/// Whether a file's first bytes are `towline flow lines` output.
pub fn towline_flow_lines(head: &[u8]) -> bool {
    head.starts_with(FLOW_LINES_HEADER.as_bytes())
}

/// The header line of `towline flow lines` output.
pub const FLOW_LINES_HEADER: &str = "line,height,x,y,z,u,v,w,vorticity_x,vorticity_y,vorticity_z,vorticity\n";

/// The comment that opens the plot of `towline flow lines --plot` (before the `<svg>` element).
pub const FLOW_LINES_PLOT_MARK: &str = "<!-- towline flow lines plot -->
";

/// Whether a file's first bytes are a `towline flow lines` plot.
pub fn towline_flow_lines_plot(head: &[u8]) -> bool {
    head.starts_with(FLOW_LINES_PLOT_MARK.as_bytes())
}

/// The header line of `towline flow sample` output.
pub const FLOW_SAMPLE_HEADER: &str = "x,y,z,u,v,w,cp,inside,outside\n";
