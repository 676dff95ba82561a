//! The resource location of `fmi2Instantiate` as a directory path (moved out of
//! `instance.rs` as it was).

use std::path::PathBuf;

/// Parses an `fmuResourceLocation` into a directory path: `file:///abs/path`,
/// `file:/abs/path` and `file://localhost/abs/path`, percent-decoded.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = uri.strip_prefix("file://localhost/") {
        format!("/{r}")
    } else if let Some(r) = uri.strip_prefix("file:///") {
        format!("/{r}")
    } else if let Some(r) = uri.strip_prefix("file://") {
        return Err(format!("resource location \"{uri}\": host \"{}\" is not local", r.split('/').next().unwrap_or("")));
    } else if let Some(r) = uri.strip_prefix("file:/") {
        format!("/{r}")
    } else {
        return Err(format!("resource location \"{uri}\" is not a file: URI"));
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let b = hex
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location \"{uri}\": bad percent escape at byte {i}"))?;
            out.push(b);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Ok(PathBuf::from(std::ffi::OsString::from_vec(out)))
    }
    #[cfg(not(unix))]
    {
        String::from_utf8(out)
            .map(PathBuf::from)
            .map_err(|_| format!("resource location \"{uri}\": not UTF-8 after decoding"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_location_forms() {
        let p = |s: &str| resource_path(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(p("file:///tmp/x/resources"), Ok("/tmp/x/resources".into()));
        assert_eq!(p("file:/tmp/x/resources/"), Ok("/tmp/x/resources/".into()));
        assert_eq!(p("file://localhost/tmp/x"), Ok("/tmp/x".into()));
        assert_eq!(p("file:///tmp/a%20b/%C3%A9"), Ok("/tmp/a b/\u{e9}".into()));
        assert!(p("file://server/share").is_err());
        assert!(p("http://x/y").is_err());
        assert!(p("/tmp/x").is_err());
        assert!(p("file:///tmp/%2").is_err());
        assert!(p("file:///tmp/%zz").is_err());
    }
}
