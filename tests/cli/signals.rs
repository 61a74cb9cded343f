//! Stopping the real binary in the middle of a long export: Ctrl-C (SIGINT), Ctrl-\ (SIGQUIT)
//! and SIGTERM remove the unfinished temporary file and exit through the handler with 130, 131
//! or 143 and one line; a file-size limit (`ulimit -f`, SIGXFSZ) makes the write fail with exit
//! 1 and one line naming the target. In every case the folder is left as it was: empty.
#![cfg(unix)]

use crate::common::{folder, names, one_line};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The binary, with no display so that it never opens a window.
fn bin() -> Command {
    let mut c = crate::common::bin();
    c.stdout(Stdio::piped()).stderr(Stdio::piped());
    c
}

/// Sends `signal` (e.g. "INT") to the child with `kill -s`.
fn send(child: &Child, signal: &str) {
    let status = Command::new("kill")
        .args(["-s", signal, &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success(), "kill -s {signal} failed");
}

/// Waits until a temporary `.NAME.XXXXXX.tmp` appears in `dir` (the write has begun), killing
/// the child and failing if the export ends or two minutes pass first.
fn wait_for_temporary(child: &mut Child, dir: &Path) {
    let start = Instant::now();
    loop {
        if names(dir)
            .iter()
            .any(|n| n.starts_with('.') && n.ends_with(".tmp"))
        {
            return;
        }
        let finished = child.try_wait().expect("child polls").is_some();
        if finished || start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!(
                "no temporary appeared in {} (finished: {finished})",
                dir.display()
            );
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Starts `export -t estevez --size SIZE -o DIR/big.exr`.
fn start_export(size: &str, out: &Path) -> Child {
    bin()
        .args(["export", "-t", "estevez", "--size", size, "-o"])
        .arg(out)
        .spawn()
        .expect("binary starts")
}

/// Interrupts an export while it writes its file and checks the clean-up.
fn interrupt_while_writing(signal: &str, code: i32) {
    let dir = folder("signals-");
    let out = dir.path().join("big.exr");
    let mut child = start_export("4096x4096", &out);
    wait_for_temporary(&mut child, dir.path());
    std::thread::sleep(Duration::from_millis(200));
    send(&child, signal);
    let o = child.wait_with_output().expect("child ends");
    let line = one_line(&o, code);
    assert_eq!(
        line,
        format!("interrupted: removed the unfinished '{}'", out.display())
    );
    assert!(
        names(dir.path()).is_empty(),
        "left: {:?}",
        names(dir.path())
    );
}

#[test]
fn sigint_while_writing_removes_the_temporary_and_exits_130() {
    interrupt_while_writing("INT", 130);
}

#[test]
fn sigterm_while_writing_removes_the_temporary_and_exits_143() {
    interrupt_while_writing("TERM", 143);
}

#[test]
fn sigquit_while_writing_removes_the_temporary_and_exits_131() {
    interrupt_while_writing("QUIT", 131);
}

#[test]
fn sigint_early_exits_130_with_nothing_written() {
    let dir = folder("signals-");
    let out = dir.path().join("big.exr");
    let child = start_export("8192x8192", &out);
    std::thread::sleep(Duration::from_millis(700));
    send(&child, "INT");
    let o = child.wait_with_output().expect("child ends");
    let line = one_line(&o, 130);
    assert!(line.starts_with("interrupted: "), "{line}");
    assert!(
        names(dir.path()).is_empty(),
        "left: {:?}",
        names(dir.path())
    );
}

#[test]
fn a_file_size_limit_fails_with_one_line_naming_the_target() {
    let dir = folder("signals-");
    let out = dir.path().join("x.exr");
    let script = format!(
        "ulimit -f 100; exec \"$0\" export -t estevez --size 2048 -o '{}'",
        out.display()
    );
    let o = Command::new("bash")
        .args(["-c", &script, env!("CARGO_BIN_EXE_terminator-explorer")])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("bash runs");
    let line = one_line(&o, 1);
    assert!(line.contains(&format!("'{}'", out.display())), "{line}");
    assert!(line.contains("File too large"), "{line}");
    assert!(!line.contains(".tmp"), "{line}");
    assert!(
        names(dir.path()).is_empty(),
        "left: {:?}",
        names(dir.path())
    );
}
