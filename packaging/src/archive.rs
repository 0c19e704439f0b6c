//! Writing the FMU: a zip archive with deflated entries and forward-slash paths.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

/// One file of the archive.
pub struct Entry {
    pub name: String,
    pub data: Vec<u8>,
    pub executable: bool,
}

impl Entry {
    pub fn new(name: impl Into<String>, data: Vec<u8>) -> Self {
        Self {
            name: name.into(),
            data,
            executable: false,
        }
    }

    /// Marks the entry executable (mode 755 instead of 644) for tools that extract with modes.
    pub fn executable(mut self) -> Self {
        self.executable = true;
        self
    }
}

/// Writes `entries` to the zip archive `path`, creating its folder. The archive is written
/// beside its final name and renamed into place, so a failed run never leaves half an FMU.
pub fn write(path: &Path, entries: &[Entry]) -> Result<(), String> {
    let folder = path
        .parent()
        .ok_or_else(|| format!("{} has no parent folder", path.display()))?;
    std::fs::create_dir_all(folder)
        .map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
    let partial = path.with_extension("fmu.partial");
    let result = write_to(&partial, entries).and_then(|()| {
        std::fs::rename(&partial, path).map_err(|e| {
            format!(
                "cannot move {} to {}: {e}",
                partial.display(),
                path.display()
            )
        })
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&partial);
    }
    result
}

fn write_to(path: &Path, entries: &[Entry]) -> Result<(), String> {
    let file = File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let failed = |e: &dyn std::fmt::Display| format!("cannot write {}: {e}", path.display());
    for entry in entries {
        if entry.name.contains('\\') || entry.name.starts_with('/') {
            return Err(format!(
                "archive path {:?} must be relative with forward slashes",
                entry.name
            ));
        }
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .unix_permissions(if entry.executable { 0o755 } else { 0o644 });
        zip.start_file(entry.name.as_str(), options)
            .map_err(|e| failed(&e))?;
        zip.write_all(&entry.data).map_err(|e| failed(&e))?;
    }
    zip.finish().map_err(|e| failed(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;
    use std::path::PathBuf;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "spine-packaging-test-{}-{name}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn archive_lists_the_three_entries_deflated_and_reads_back() {
        let dir = scratch("three");
        let path = dir.join("fmu").join("SpineEjection.fmu");
        let xml = b"<?xml version=\"1.0\"?><fmiModelDescription/>".repeat(50);
        let binary: Vec<u8> = (0..10_000u32).map(|i| (i % 251) as u8).collect();
        let entries = [
            Entry::new("modelDescription.xml", xml.clone()),
            Entry::new("binaries/linux64/SpineEjection.so", binary.clone()).executable(),
            Entry::new("documentation/index.html", b"<html></html>".to_vec()),
        ];
        write(&path, &entries).unwrap();
        assert!(!path.with_extension("fmu.partial").exists());

        let mut zip = zip::ZipArchive::new(File::open(&path).unwrap()).unwrap();
        let names: Vec<&str> = zip.file_names().collect();
        assert_eq!(names.len(), 3);
        for expected in [
            "modelDescription.xml",
            "binaries/linux64/SpineEjection.so",
            "documentation/index.html",
        ] {
            assert!(
                names.contains(&expected),
                "{expected} missing from {names:?}"
            );
        }
        for (name, data) in [
            ("modelDescription.xml", &xml),
            ("binaries/linux64/SpineEjection.so", &binary),
        ] {
            let mut file = zip.by_name(name).unwrap();
            assert_eq!(file.compression(), CompressionMethod::Deflated);
            let mut read = Vec::new();
            file.read_to_end(&mut read).unwrap();
            assert_eq!(&read, data, "{name}");
        }
        let so = zip.by_name("binaries/linux64/SpineEjection.so").unwrap();
        assert_eq!(so.unix_mode().map(|m| m & 0o777), Some(0o755));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn rewriting_replaces_the_previous_archive() {
        let dir = scratch("rewrite");
        let path = dir.join("a.fmu");
        write(&path, &[Entry::new("old.txt", b"old".to_vec())]).unwrap();
        write(&path, &[Entry::new("new.txt", b"new".to_vec())]).unwrap();
        let zip = zip::ZipArchive::new(File::open(&path).unwrap()).unwrap();
        assert_eq!(zip.file_names().collect::<Vec<_>>(), ["new.txt"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn backslash_paths_are_refused_and_leave_nothing_behind() {
        let dir = scratch("backslash");
        let path = dir.join("bad.fmu");
        let err = write(&path, &[Entry::new("binaries\\linux64\\x.so", vec![1])]).unwrap_err();
        assert!(err.contains("forward slashes"), "{err}");
        assert!(!path.exists());
        assert!(!path.with_extension("fmu.partial").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
