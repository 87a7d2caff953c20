//! Reading an input file (scenario or measured CSV) as UTF-8 text of bounded size: a regular
//! file larger than the bound is refused from its metadata without being read, and anything
//! else (a pipe, a device such as /dev/zero) is read through a limit of one byte more than the
//! bound, so that no input can make the report read without end.

use std::fs::File;
use std::io::Read;
use std::path::Path;

/// The text of the file at `path`, or a message saying why not (the caller names the file).
pub fn read_text(path: &Path, max_bytes: usize) -> Result<String, String> {
    let file = File::open(path).map_err(|e| format!("cannot be read: {e}"))?;
    let meta = file
        .metadata()
        .map_err(|e| format!("cannot be read: {e}"))?;
    if meta.is_dir() {
        return Err("is a directory, not a file".into());
    }
    let too_large = || format!("is larger than {max_bytes} bytes, the most that is read");
    if meta.is_file() && meta.len() > max_bytes as u64 {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    file.take(max_bytes as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot be read: {e}"))?;
    if bytes.len() > max_bytes {
        return Err(too_large());
    }
    if bytes.starts_with(&[0xff, 0xfe]) || bytes.starts_with(&[0xfe, 0xff]) {
        return Err("is UTF-16 text; save it as UTF-8".into());
    }
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_and_encodings() {
        let dir = std::env::temp_dir().join(format!("truckride-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.txt");
        std::fs::write(&path, "héllo").unwrap();
        assert_eq!(read_text(&path, 100).unwrap(), "héllo");
        assert!(read_text(&path, 3)
            .unwrap_err()
            .contains("larger than 3 bytes"));
        std::fs::write(&path, [0xff, 0xfe, b'{', 0]).unwrap();
        assert!(read_text(&path, 100).unwrap_err().contains("UTF-16"));
        std::fs::write(&path, [b'{', 0xc3]).unwrap();
        assert!(read_text(&path, 100).unwrap_err().contains("offset 1"));
        assert!(read_text(&dir, 100).unwrap_err().contains("directory"));
        assert!(read_text(&dir.join("missing"), 100)
            .unwrap_err()
            .contains("cannot be read"));
        #[cfg(target_os = "linux")]
        assert!(read_text(Path::new("/dev/zero"), 1 << 20)
            .unwrap_err()
            .contains("larger than"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
