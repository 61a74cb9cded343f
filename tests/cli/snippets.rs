//! Compiles the generated snippets with the real compilers and checks them against the core:
//! C++ with g++, Rust with rustc (against the glam the build already compiled), GLSL with
//! glslang's validator (installed by `.ci/install-deps.sh`).

// Test and benchmark helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use terminator_core::renderer::Renderer;
use terminator_core::snippet::{Lang, snippet};
use terminator_core::{Params, Technique, TechniqueRef, UserRef, UserTechnique, Vec3};

/// The defaults, and the options off with an offset short of 1 (so the shading offset's
/// frequency is not 2).
fn variants() -> [Params; 2] {
    [
        Params::default(),
        Params {
            offset: 0.9,
            ..Params::options_off()
        },
    ]
}

/// User techniques: the shipped example files, and expressions over every variable and
/// function of the expression language.
fn user_techniques() -> Vec<TechniqueRef> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques");
    let mut out: Vec<TechniqueRef> = ["eq3.toml", "cosine-power.toml", "schussler.toml"]
        .iter()
        .map(|f| UserRef::new(UserTechnique::load(&dir.join(f)).unwrap()).into())
        .collect();
    let k = terminator_core::expr::ParamDecl {
        name: "k".into(),
        min: 0.0,
        max: 4.0,
        default: 2.5,
    };
    for (n, expr) in [
        "clamp(0.5 + y - x * 0.3, 0, 1) * step(0, ng_wi) + -abs(sin_x - ng_ns) * 0.1",
        "lerp(1, cos(x + y) / max(ns_wi, 0.001), k / 4) * exp(ln(max(sin_x, 0.5))) + atan(asin(0.5)) * tan(0.1) - min(pi, sqrt(k)) * 0.01",
        "smoothstep(0, sin(alpha + delta * (1 - ng_ns)), ng_wi) ^ k",
    ]
    .iter()
    .enumerate()
    {
        let t = UserTechnique::new(&format!("user{n}"), expr, vec![k.clone()], "").unwrap();
        out.push(UserRef::new(t).into());
    }
    out
}

/// Every technique under test with its parameters and a name for its module.
fn cases() -> Vec<(String, TechniqueRef, Params)> {
    let mut out = Vec::new();
    for (n, p) in variants().into_iter().enumerate() {
        for t in Technique::ALL {
            out.push((module_name(t.id(), n), t.into(), p));
        }
        for t in user_techniques() {
            out.push((module_name(t.id(), n), t, p));
        }
        // Each renderer's own code for what it ships (and a user technique, its own under
        // any renderer).
        for renderer in Renderer::ALL.into_iter().skip(1) {
            let p = Params { renderer, ..p };
            for &t in renderer.ships() {
                let name = module_name(&format!("{}_{}", renderer.id(), t.id()), n);
                out.push((name, t.into(), p));
            }
        }
    }
    out
}

/// Unit vectors: random ones and the framework's coplanar edge cases.
fn samples() -> Vec<[Vec3; 3]> {
    let mut state = 99u64;
    let mut rand = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    };
    let mut out: Vec<[Vec3; 3]> = (0..400)
        .map(|_| [0; 3].map(|_| Vec3::new(rand(), rand(), rand()).normalize()))
        .collect();
    for (x, y) in [
        (0.0f32, 0.0f32),
        (0.0, 1.5),
        (1.57, -0.3),
        (0.7, 0.8707),
        (0.3, -1.5),
        // Grazing the geometric horizon, and below it.
        (0.4, 1.1707963),
        (0.4, 1.3),
    ] {
        let f = terminator_core::Point::new(x, y).frame();
        out.push([f.ng, f.ns, f.wi]);
    }
    // Ns = Ng with the light below, and Ns facing away from Ng.
    let z = Vec3::Z;
    out.push([z, z, Vec3::new(0.6, 0.0, -0.8)]);
    out.push([z, -z, Vec3::new(0.6, 0.0, 0.8)]);
    out
}

fn input_text(samples: &[[Vec3; 3]]) -> String {
    samples
        .iter()
        .map(|s| {
            s.iter()
                .flat_map(|v| v.to_array())
                .map(|c| format!("{c:e}"))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

/// Runs a program with the samples on stdin and parses one line of values per sample.
fn run_program(program: &Path, samples: &[[Vec3; 3]]) -> Vec<Vec<f32>> {
    let mut child = Command::new(program)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("compiled program runs");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input_text(samples).as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// Checks the program's output against the core: one column per case.
fn check(values: &[Vec<f32>], samples: &[[Vec3; 3]], lang: &str) {
    assert_eq!(values.len(), samples.len(), "{lang}: one line per sample");
    let cases = cases();
    for (row, s) in values.iter().zip(samples) {
        assert_eq!(row.len(), cases.len(), "{lang}: one value per case");
        for ((name, t, p), got) in cases.iter().zip(row) {
            let want = t.g_vector(s[0], s[1], s[2], p);
            // User expressions run through libm's transcendental functions, which may differ
            // from Rust's in the last bits.
            let tol = if t.user().is_some() { 2e-5 } else { 1e-5 };
            assert!(
                (want - got).abs() < tol,
                "{lang} {name} {p:?} at {s:?}: core {want}, snippet {got}"
            );
        }
    }
}

fn module_name(id: &str, n: usize) -> String {
    format!("st_{}_{n}", id.replace('-', "_"))
}

#[test]
fn cpp_snippets_compile_and_match_the_core() {
    let dir = tempfile::tempdir().unwrap();
    let mut main = String::from("#include <algorithm>\n#include <cmath>\n#include <cstdio>\n");
    // The including code has its own Vec3: the snippets must use it.
    main += "#define SHADOW_TERMINATOR_HAVE_VEC3\nstruct Vec3 { float x, y, z; };\n";
    let mut calls = String::new();
    for (name, t, p) in cases() {
        std::fs::write(
            dir.path().join(format!("{name}.hpp")),
            snippet(&t, &p, Lang::Cpp),
        )
        .unwrap();
        main += &format!("namespace {name} {{\n#include \"{name}.hpp\"\n}}\n");
        calls +=
            &format!("        std::printf(\"%.9g \", {name}::shadow_terminator(ng, ns, wi));\n");
    }
    main += "int main() {\n    Vec3 ng, ns, wi;\n";
    main += "    while (std::scanf(\"%f %f %f %f %f %f %f %f %f\", &ng.x, &ng.y, &ng.z, &ns.x, &ns.y, &ns.z, &wi.x, &wi.y, &wi.z) == 9) {\n";
    main += &calls;
    main += "        std::printf(\"\\n\");\n    }\n}\n";
    let src = dir.path().join("main.cpp");
    std::fs::write(&src, main).unwrap();
    let exe = dir.path().join("main");
    let out = Command::new("g++")
        .args(["-std=c++17", "-O1", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&exe)
        .arg(&src)
        .output()
        .expect("g++ is installed");
    assert!(
        out.status.success(),
        "g++ failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let samples = samples();
    check(&run_program(&exe, &samples), &samples, "C++");
    // The standalone header compiles on its own too, with its own Vec3.
    let alone = dir.path().join("alone.cpp");
    std::fs::write(&alone, snippet(Technique::DreamWorks, &Params::default(), Lang::Cpp) + "int main() { return shadow_terminator({0, 0, 1}, {0, 0, 1}, {0, 0, 1}) == 1.0f ? 0 : 1; }\n").unwrap();
    let exe2 = dir.path().join("alone");
    let out = Command::new("g++")
        .args(["-std=c++17", "-Wall", "-Werror", "-o"])
        .arg(&exe2)
        .arg(&alone)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(Command::new(&exe2).status().unwrap().success());
}

/// glam's compiled library in this build's dependency folder.
fn glam_rlib() -> (PathBuf, PathBuf) {
    let deps = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf();
    let rlib = std::fs::read_dir(&deps)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with("libglam-") && n.ends_with(".rlib")
        })
        .expect("glam was compiled for this build");
    (deps, rlib)
}

#[test]
fn rust_snippets_compile_and_match_the_core() {
    let dir = tempfile::tempdir().unwrap();
    let mut main = String::from("use std::io::BufRead;\n");
    let mut calls = String::new();
    for (name, t, p) in cases() {
        let file = dir.path().join(format!("{name}.rs"));
        std::fs::write(&file, snippet(&t, &p, Lang::Rust)).unwrap();
        main += &format!(
            "#[allow(dead_code)] mod {name} {{ include!({:?}); }}\n",
            file.display().to_string()
        );
        calls += &format!("        print!(\"{{}} \", {name}::shadow_terminator(ng, ns, wi));\n");
    }
    main += "fn main() {\n    for line in std::io::stdin().lock().lines() {\n";
    main += "        let v: Vec<f32> = line.unwrap().split_whitespace().map(|s| s.parse().unwrap()).collect();\n";
    main += "        let (ng, ns, wi) = (glam::Vec3::new(v[0], v[1], v[2]), glam::Vec3::new(v[3], v[4], v[5]), glam::Vec3::new(v[6], v[7], v[8]));\n";
    main += &calls;
    main += "        println!();\n    }\n}\n";
    let src = dir.path().join("main.rs");
    std::fs::write(&src, main).unwrap();
    let (deps, rlib) = glam_rlib();
    let exe = dir.path().join("main");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_owned());
    let out = Command::new(rustc)
        .args(["--edition", "2021", "-D", "warnings", "-o"])
        .arg(&exe)
        .arg("-L")
        .arg(format!("dependency={}", deps.display()))
        .arg("--extern")
        .arg(format!("glam={}", rlib.display()))
        .arg(&src)
        .output()
        .expect("rustc runs");
    assert!(
        out.status.success(),
        "rustc failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let samples = samples();
    check(&run_program(&exe, &samples), &samples, "Rust");
}

#[test]
fn glsl_snippets_validate() {
    let validator = Command::new("glslangValidator").arg("--version").output();
    if validator.is_err() {
        // Without the validator (it comes from Debian's glslang-tools, which CI installs), fall
        // back to a structural check, and fail in CI so the real check is never skipped there.
        assert!(
            std::env::var_os("CI").is_none(),
            "glslangValidator is missing in CI"
        );
        for (_, t, p) in cases() {
            let s = snippet(&t, &p, Lang::Glsl);
            assert!(s.contains("float shadow_terminator(vec3 ng, vec3 ns, vec3 wi) {"));
            assert!(!s.contains("std::") && !s.contains("_f32") && !s.contains("0f"));
        }
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for (name, t, p) in cases() {
        let shader = format!(
            "#version 450\n{}\nlayout(location = 0) out vec4 color;\nvoid main() {{\n    color = vec4(shadow_terminator(vec3(0.0, 0.0, 1.0), normalize(vec3(0.3, 0.0, 1.0)), normalize(vec3(1.0, 0.0, 0.2))));\n}}\n",
            snippet(&t, &p, Lang::Glsl)
        );
        let path = dir.path().join(format!("{name}.frag"));
        std::fs::write(&path, shader).unwrap();
        let out = Command::new("glslangValidator")
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
}

#[test]
fn snippet_command_prints_and_writes() {
    let bin = env!("CARGO_BIN_EXE_terminator-explorer");
    let out = Command::new(bin)
        .args([
            "snippet",
            "-t",
            "dreamworks",
            "--lang",
            "hlsl",
            "--preset",
            "moonray",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("float shadow_terminator(float3 ng, float3 ns, float3 wi)"),
        "{text}"
    );
    assert!(
        text.contains("0.01999") && text.contains("0.14944"),
        "MoonRay's constants baked in:\n{text}"
    );
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("st.osl");
    let out = Command::new(bin)
        .args(["snippet", "-t", "chiang", "--lang", "osl", "-o"])
        .arg(&file)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(
        std::fs::read_to_string(&file)
            .unwrap()
            .contains("vector ng")
    );
    let out = Command::new(bin)
        .args(["snippet", "-t", "chiang", "--lang", "cobol"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("'cobol'") && err.contains("glsl") && err.trim().lines().count() == 1,
        "{err}"
    );
}
