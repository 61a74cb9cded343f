//! Output paths that are not plain new files, through the real binary: a symbolic link is
//! written through (the file it points to is replaced, the link stays), a dangling link is
//! refused, and a bad path gets one line that names what is wrong and the path asked for, never
//! the temporary file.
#![cfg(unix)]

use crate::common::{folder, names, one_line, run};
use std::path::Path;

fn is_link(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink())
}

#[test]
fn export_through_a_symlink_writes_its_target_and_keeps_the_link() {
    use std::os::unix::fs::PermissionsExt;
    let dir = folder("output-paths-");
    let real = dir.path().join("renders");
    std::fs::create_dir(&real).expect("folder");
    let target = real.join("heat.png");
    std::fs::write(&target, b"old").expect("target written");
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o640)).expect("chmod");
    let link = dir.path().join("latest.png");
    std::os::unix::fs::symlink("renders/heat.png", &link).expect("link");

    let o = run(&[
        "export",
        "-t",
        "estevez",
        "--size",
        "32",
        "-o",
        &link.to_string_lossy(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(is_link(&link), "the link was replaced");
    assert_eq!(
        std::fs::read_link(&link).expect("link reads"),
        Path::new("renders/heat.png")
    );
    let bytes = std::fs::read(&target).expect("target reads");
    assert!(
        bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
        "the target is not the new PNG"
    );
    let mode = std::fs::metadata(&target)
        .expect("meta")
        .permissions()
        .mode();
    assert_eq!(mode & 0o777, 0o640);
    assert_eq!(names(dir.path()), ["latest.png", "renders"]);
    assert_eq!(names(&real), ["heat.png"]);
}

#[test]
fn snippet_through_a_symlink_writes_its_target() {
    let dir = folder("output-paths-");
    let target = dir.path().join("fix.glsl");
    std::fs::write(&target, b"old").expect("target written");
    let link = dir.path().join("link.glsl");
    std::os::unix::fs::symlink(&target, &link).expect("link");
    let o = run(&[
        "snippet",
        "-t",
        "estevez",
        "--lang",
        "glsl",
        "-o",
        &link.to_string_lossy(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(is_link(&link));
    assert_ne!(std::fs::read(&target).expect("target reads"), b"old");
    assert_eq!(names(dir.path()), ["fix.glsl", "link.glsl"]);
}

#[test]
fn a_dangling_symlink_is_refused_and_nothing_is_created() {
    let dir = folder("output-paths-");
    let link = dir.path().join("out.png");
    std::os::unix::fs::symlink("gone/missing.png", &link).expect("link");
    let link_arg = link.to_string_lossy().into_owned();
    for args in [
        vec!["export", "-t", "estevez", "--size", "32", "-o", &link_arg],
        vec!["figure", "--panel-size", "32", "-o", &link_arg],
    ] {
        let line = one_line(&run(&args), 1);
        assert!(line.contains(&format!("'{link_arg}'")), "{line}");
        assert!(line.contains("symbolic link to a missing file"), "{line}");
        assert!(!line.contains(".tmp"), "{line}");
        assert!(is_link(&link));
        assert_eq!(names(dir.path()), ["out.png"]);
    }
}

#[test]
fn a_file_where_the_folder_should_be_is_named_as_such() {
    let dir = folder("output-paths-");
    let pf = dir.path().join("pf");
    std::fs::write(&pf, b"").expect("file written");
    for out in [pf.join("x.png"), pf.join("sub/x.png")] {
        let out = out.to_string_lossy().into_owned();
        let line = one_line(
            &run(&["export", "-t", "estevez", "--size", "8", "-o", &out]),
            1,
        );
        assert!(line.contains(&format!("'{out}'")), "{line}");
        assert!(
            line.contains(&format!("'{}' is a file, not a folder", pf.display())),
            "{line}"
        );
        assert!(!line.contains("does not exist"), "{line}");
    }
    assert_eq!(names(dir.path()), ["pf"]);
}

#[cfg(target_os = "linux")]
#[test]
fn failures_under_proc_name_the_target_not_the_temporary() {
    for args in [
        [
            "export",
            "-t",
            "estevez",
            "--size",
            "8",
            "-o",
            "/proc/x.png",
        ],
        [
            "snippet",
            "-t",
            "estevez",
            "-o",
            "/proc/x.cpp",
            "--lang",
            "cpp",
        ],
    ] {
        let out = args[args.iter().position(|a| *a == "-o").expect("has -o") + 1];
        let line = one_line(&run(&args), 1);
        assert!(line.contains(&format!("'{out}'")), "{line}");
        assert!(
            !line.contains(".tmp") && !line.contains("at path"),
            "{line}"
        );
    }
}
