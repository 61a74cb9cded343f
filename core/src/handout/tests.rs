use super::*;
use crate::renderer::Renderer;

/// A handout small and quick enough for a test: 64-pixel panels, 48-pixel spheres at one
/// sample, claims on a 128² grid.
fn small(params: Params) -> Handout {
    Handout {
        grid: GridSize::square(128).unwrap(),
        panel_size: 64,
        scene: Scene {
            size: 48,
            spp: 1,
            ..Scene::default()
        },
        ..Handout::new(params)
    }
}

/// Every file the page links is made, and every file made is linked.
#[test]
fn the_page_links_every_file_it_comes_with() {
    let files = small(Params::default()).files().unwrap();
    let names: Vec<&str> = files.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, FILES);
    let html = String::from_utf8(files[0].1.clone()).unwrap();
    let linked: Vec<&str> = html
        .split("src=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .collect();
    let mut figures: Vec<&str> = names[1..].to_vec();
    figures.sort_unstable();
    let mut sorted = linked.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, figures, "{linked:?}");
    // Offline: nothing is fetched from anywhere.
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "a link off the page"
    );
    assert!(!html.contains("<script"), "a script");
    assert!(html.contains("@media print") && html.contains("break-before: page"));
    for (name, bytes) in &files[1..] {
        if name.ends_with(".png") {
            let img = image::load_from_memory(bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(img.width() > 64 && img.height() > 32, "{name}");
        } else {
            let svg = std::str::from_utf8(bytes).unwrap();
            assert!(
                svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
                "{name}"
            );
        }
    }
}

/// The claims table says what `judge_all` says: each claim's mark and number.
#[test]
fn the_claims_table_is_the_claims_at_the_parameters() {
    for alpha in [0.05, 0.45] {
        let params = Params {
            alpha,
            ..Params::default()
        };
        let h = small(params);
        let verdicts = h.verdicts();
        let html = page::page(&h, &verdicts, true);
        for v in &verdicts {
            let row_start = html
                .find(&format!("id=\"claim-{}\"", v.id))
                .unwrap_or_else(|| panic!("no row for {}", v.id));
            let row = &html[row_start..row_start + html[row_start..].find("</tr>").unwrap()];
            let mark = if v.holds { "✓" } else { "✗" };
            assert!(row.contains(mark), "{} at α = {alpha}: {row}", v.id);
            assert!(row.contains(&escape(&v.check())), "{row}");
        }
        let hold = verdicts.iter().filter(|v| v.holds).count();
        assert!(html.contains(&format!("{hold} of {} hold", verdicts.len())));
    }
    // α = 0.45 passes the guard band: DreamWorks no longer leaves the light away from the
    // horizon alone, and the page's text says so where it describes (e).
    let wide = small(Params {
        alpha: 0.45,
        ..Params::default()
    });
    let verdicts = wide.verdicts();
    assert!(verdicts.iter().any(|v| !v.holds));
    let html = page::page(&wide, &verdicts, true);
    assert!(
        html.contains("dims light away from the horizon too"),
        "{html}"
    );
    assert!(!html.contains("nothing elsewhere") && !html.contains("softens only the fringe"));
    assert!(!html.contains("what the talk's §2 says Chiang costs"));
    let talk = small(Params::default());
    let html = page::page(&talk, &talk.verdicts(), true);
    assert!(html.contains("nothing elsewhere") && html.contains("softens only the fringe"));
}

/// The page states its parameters, the tool and how to make each figure again.
#[test]
fn the_page_says_where_its_numbers_come_from() {
    let h = small(Params {
        alpha: 0.08,
        delta: 0.2,
        smoothing: false,
        ..Params::default()
    });
    let html = page::page(&h, &h.verdicts(), true);
    assert!(
        html.contains("α = 0.0800 rad") && html.contains("δ = 0.2000 rad"),
        "{html}"
    );
    assert!(
        html.contains(&escape("Chiang's smoothing off, the talk's Eq. 1")),
        "{html}"
    );
    // The snippet's command takes only what the snippet reads.
    assert!(
        html.contains("--lang cpp --alpha 0.08 --delta 0.2</code>"),
        "{html}"
    );
    assert!(html.contains("--alpha 0.08 --delta 0.2 --no-smoothing"));
    assert!(html.contains(&h.software));
    assert!(html.contains("metrics --claims --size 128"));
}

/// Under a renderer the panels are those it ships, the parameters say so, and the
/// difference map falls back where DreamWorks is not shipped.
#[test]
fn a_renderer_shows_what_it_ships() {
    let cycles = small(Params {
        renderer: Renderer::Cycles,
        ..Params::default()
    });
    let panels = cycles.panels();
    assert!(
        panels
            .iter()
            .all(|t| Renderer::Cycles.ships().contains(&t.builtin().unwrap()))
    );
    assert!(!panels.iter().any(|t| t.is(Technique::DreamWorks)));
    let (a, b) = cycles.difference_pair().unwrap();
    assert!(
        b.is(Technique::Harsh) && !a.is(Technique::Harsh),
        "{a} − {b}"
    );
    let html = page::page(&cycles, &cycles.verdicts(), true);
    assert!(html.contains("--renderer cycles") && html.contains("Cycles"));
    assert!(
        !html.contains("snippet -t dreamworks"),
        "Cycles ships no DreamWorks listing"
    );
    // The text speaks of the panels shown, and only of them.
    assert!(html.contains("ships no DreamWorks fix"));
    assert!(
        !html.contains("(a) None") && !html.contains("(e) DreamWorks"),
        "{html}"
    );
    assert!(html.contains("(b) Harsh culls the light below the horizon"));
    assert!(html.contains("checked with the paper's formula"));
    let moonray = small(Params {
        renderer: Renderer::MoonRay,
        ..Params::default()
    });
    let (a, b) = moonray.difference_pair().unwrap();
    assert!(a.is(Technique::DreamWorks) && b.is(Technique::Chiang));
}

/// Writing makes the folder, puts every file in it, and replaces an earlier handout; a path
/// that is a file is refused and kept, and bad parameters write nothing.
#[test]
fn writing_fills_the_folder_or_leaves_it_as_it_was() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("lesson");
    let h = small(Params::default());
    let written = h.write(&dir).unwrap();
    assert_eq!(written.len(), FILES.len());
    for name in FILES {
        assert!(dir.join(name).is_file(), "{name}");
    }
    // Again, over the first.
    assert_eq!(h.write(&dir).unwrap().len(), FILES.len());
    let entries = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(entries, FILES.len(), "a temporary left behind");
    // A file where the folder should be.
    let file = tmp.path().join("a-file");
    std::fs::write(&file, "keep me").unwrap();
    let err = h.write(&file).unwrap_err().to_string();
    assert!(err.contains("a-file") && err.contains("folder"), "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    // A folder in a file's place, or someone's own file of the same name: refused before
    // anything is written.
    let other = tmp.path().join("other");
    std::fs::create_dir(&other).unwrap();
    std::fs::write(other.join("figure-1.png"), "my own figure").unwrap();
    let err = h.write(&other).unwrap_err().to_string();
    assert!(
        err.contains("figure-1.png") && err.contains("no earlier handout"),
        "{err}"
    );
    assert_eq!(std::fs::read_dir(&other).unwrap().count(), 1);
    std::fs::remove_file(dir.join("spheres.png")).unwrap();
    std::fs::create_dir(dir.join("spheres.png")).unwrap();
    let before = std::fs::read(dir.join("index.html")).unwrap();
    let redo = small(Params {
        alpha: 0.3,
        ..Params::default()
    });
    let err = redo.write(&dir).unwrap_err().to_string();
    assert!(
        err.contains("spheres.png") && err.contains("in the way"),
        "{err}"
    );
    assert_eq!(
        std::fs::read(dir.join("index.html")).unwrap(),
        before,
        "a file replaced"
    );
    // Bad parameters: nothing made.
    let bad = small(Params {
        alpha: -1.0,
        ..Params::default()
    });
    let nowhere = tmp.path().join("never");
    assert!(bad.write(&nowhere).is_err());
    assert!(!nowhere.exists());
}

/// A FIFO, a link to `/dev/zero` or a huge file where `index.html` goes is never read whole or
/// waited on: the FIFO and the link are in the way, the huge file is someone's own page.
#[cfg(unix)]
#[test]
fn odd_files_in_the_page_s_place_are_refused_without_reading_them() {
    let tmp = tempfile::tempdir().unwrap();
    let h = small(Params::default());
    let fifo_dir = tmp.path().join("fifo");
    std::fs::create_dir(&fifo_dir).unwrap();
    let fifo = fifo_dir.join("index.html");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let zero_dir = tmp.path().join("zero");
    std::fs::create_dir(&zero_dir).unwrap();
    std::os::unix::fs::symlink("/dev/zero", zero_dir.join("index.html")).unwrap();
    for dir in [&fifo_dir, &zero_dir] {
        let err = h.write(dir).unwrap_err().to_string();
        assert!(
            err.contains("index.html") && err.contains("in the way"),
            "{err}"
        );
        assert_eq!(std::fs::read_dir(dir).unwrap().count(), 1);
    }
    // A 3 GB sparse page: only its head is read (the test would take gigabytes otherwise).
    let huge_dir = tmp.path().join("huge");
    std::fs::create_dir(&huge_dir).unwrap();
    let huge = std::fs::File::create(huge_dir.join("index.html")).unwrap();
    huge.set_len(3 << 30).unwrap();
    assert!(!is_earlier_handout(&huge_dir.join("index.html")));
    let err = h.write(&huge_dir).unwrap_err().to_string();
    assert!(err.contains("no earlier handout"), "{err}");
    assert_eq!(
        std::fs::metadata(huge_dir.join("index.html"))
            .unwrap()
            .len(),
        3 << 30
    );
}

/// While one handout is being written into a folder, a second one there is refused in one line
/// and writes nothing; once the first ends, it goes through.
#[test]
fn a_second_handout_into_the_same_folder_at_once_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("lesson");
    let h = small(Params::default());
    h.write(&dir).unwrap();
    let before: Vec<Vec<u8>> = FILES
        .iter()
        .map(|n| std::fs::read(dir.join(n)).unwrap())
        .collect();
    let first = std::fs::File::open(&dir).unwrap();
    first.lock().unwrap();
    let other = small(Params {
        alpha: 0.2,
        ..Params::default()
    });
    let err = other.write(&dir).unwrap_err().to_string();
    assert!(err.contains("another handout is being written"), "{err}");
    let after: Vec<Vec<u8>> = FILES
        .iter()
        .map(|n| std::fs::read(dir.join(n)).unwrap())
        .collect();
    assert!(before == after, "a file was replaced");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), FILES.len());
    drop(first);
    other.write(&dir).unwrap();
    assert_ne!(std::fs::read(dir.join("index.html")).unwrap(), before[0]);
}

/// A figure an earlier handout had and this one does not is removed with the swap, so the
/// folder holds one handout, not two mixed.
#[test]
fn a_figure_the_new_handout_lacks_goes_with_the_old_one() {
    let tmp = tempfile::tempdir().unwrap();
    let h = small(Params::default());
    h.write(tmp.path()).unwrap();
    std::fs::write(tmp.path().join("mine.txt"), "my notes").unwrap();
    let names: Vec<&'static str> = FILES
        .into_iter()
        .filter(|n| *n != "difference.png")
        .collect();
    remove_dropped(tmp.path(), &names);
    assert!(!tmp.path().join("difference.png").exists());
    assert!(tmp.path().join("index.html").exists());
    assert_eq!(
        std::fs::read_to_string(tmp.path().join("mine.txt")).unwrap(),
        "my notes"
    );
}

/// Folders are made one at a time and only those this call made are its own: a folder that
/// exists (another writer's, made a moment before) is never listed, so never removed.
#[test]
fn only_the_folders_a_handout_made_are_taken_away_again() {
    let tmp = tempfile::tempdir().unwrap();
    let deep = tmp.path().join("g/a/b");
    let made = make_folders(&deep).unwrap();
    assert_eq!(
        made,
        [tmp.path().join("g"), tmp.path().join("g/a"), deep.clone()]
    );
    assert!(make_folders(&deep).unwrap().is_empty());
    // A refused second writer leaves the first one's new folder.
    let dir = tmp.path().join("new");
    let h = small(Params::default());
    let first = h.stage(&dir).unwrap();
    assert!(h.stage(&dir).is_err());
    assert!(dir.is_dir());
    first.commit().unwrap();
    assert!(dir.join("index.html").is_file());
    // A dangling link in the folder's place says so.
    #[cfg(unix)]
    {
        let link = tmp.path().join("link");
        std::os::unix::fs::symlink("gone", &link).unwrap();
        let err = h.write(&link).unwrap_err().to_string();
        assert!(
            err.contains("symbolic link to a missing folder ('gone')"),
            "{err}"
        );
    }
}
