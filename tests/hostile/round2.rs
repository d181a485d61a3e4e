//! The second hostile round: sockets that never answer, files whose tokens would cost more
//! than the file, outputs with no budget, exports that must read back or be refused, and
//! exports that run at once or are interrupted.

use std::ffi::OsStr;
use std::os::unix::net::UnixStream;
use std::os::unix::process::ExitStatusExt;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use super::{CPU_MEMORY, DEADLINE, Fixtures};

/// What a run printed and how it ended.
pub struct Run {
    pub code: Option<i32>,
    pub signal: Option<i32>,
    pub stdout: String,
    pub stderr: String,
    pub elapsed: Duration,
}

/// Runs the binary with `args` and `envs` under an address-space limit of `memory_kib`,
/// killed (by `timeout`) at the deadline, with both outputs kept.
pub fn run(args: &[&str], envs: &[(&str, &OsStr)], memory_kib: u64) -> Run {
    let start = Instant::now();
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v {memory_kib} && exec timeout -s KILL {} \"$0\" \"$@\"",
            DEADLINE.as_secs()
        ))
        .arg(env!("CARGO_BIN_EXE_hyperarc"))
        .args(args)
        .env("RUST_BACKTRACE", "0")
        .envs(envs.iter().copied())
        .stdin(Stdio::null())
        .output()
        .expect("spawn");
    let run = Run {
        code: out.status.code(),
        signal: out.status.signal(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        elapsed: start.elapsed(),
    };
    let what = format!("{args:?}: {}", run.stderr);
    assert!(!run.stderr.contains("panicked"), "{what}: panicked");
    assert_ne!(run.code, Some(137), "{what}: killed at the deadline");
    assert_eq!(run.signal, None, "{what}: killed by a signal");
    run
}

/// A listener that never accepts, with a backlog of 0 (which std cannot ask for, hence
/// libc), filled so that one more `connect` blocks for ever. The connections are kept
/// open (and the blocked thread stays blocked) until the test ends.
fn deaf_socket(f: &Fixtures) -> (std::os::fd::OwnedFd, Vec<UnixStream>) {
    use std::os::fd::FromRawFd;
    use std::os::unix::ffi::OsStrExt;
    let path = f.0.join("deaf.sock");
    // SAFETY: plain socket calls on a zeroed sockaddr_un we fill ourselves; the fd is
    // owned from here on.
    let fd = unsafe {
        let fd = libc::socket(libc::AF_UNIX, libc::SOCK_STREAM, 0);
        assert!(fd >= 0, "socket");
        let mut addr: libc::sockaddr_un = std::mem::zeroed();
        addr.sun_family = libc::AF_UNIX as libc::sa_family_t;
        let bytes = path.as_os_str().as_bytes();
        assert!(bytes.len() < addr.sun_path.len(), "a short socket path");
        for (d, s) in addr.sun_path.iter_mut().zip(bytes) {
            *d = *s as libc::c_char;
        }
        let len = std::mem::size_of::<libc::sockaddr_un>() as libc::socklen_t;
        assert_eq!(libc::bind(fd, (&raw const addr).cast(), len), 0, "bind");
        assert_eq!(libc::listen(fd, 0), 0, "listen");
        std::os::fd::OwnedFd::from_raw_fd(fd)
    };
    let mut held = Vec::new();
    for _ in 0..64 {
        let (tx, rx) = mpsc::channel();
        let p = path.clone();
        std::thread::spawn(move || {
            let _ = tx.send(UnixStream::connect(p));
        });
        match rx.recv_timeout(Duration::from_millis(300)) {
            Ok(Ok(s)) => held.push(s),
            Ok(Err(e)) => panic!("connect failed instead of blocking: {e}"),
            // This one blocks: the backlog is full.
            Err(_) => return (fd, held),
        }
    }
    panic!("the backlog never filled");
}

fn devices(args: &[&str], socket: &OsStr) -> Run {
    run(args, &[("SPNAV_SOCKET", socket)], CPU_MEMORY)
}

#[test]
fn a_spacenav_socket_that_never_accepts_hangs_nothing() {
    let f = Fixtures::new("spnav");
    let (_listener, _held) = deaf_socket(&f);
    let sock = f.0.join("deaf.sock");
    // `--watch S` ends at S, whatever the socket does.
    let o = devices(&["devices", "--watch", "0.5"], sock.as_os_str());
    let long = devices(&["devices", "--watch", "1.5"], sock.as_os_str());
    assert_eq!(long.code, Some(0), "{}", long.stderr);
    assert!(
        long.elapsed < Duration::from_secs(6),
        "--watch 1.5 took {:?}",
        long.elapsed
    );
    assert!(
        long.stderr
            .contains("something listens there but did not accept within 1 s"),
        "{}",
        long.stderr
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(
        o.elapsed < Duration::from_secs(5),
        "--watch 0.5 took {:?}",
        o.elapsed
    );
    assert!(
        o.stderr.contains("did not accept in the 0.5 s watched"),
        "names the deaf daemon: {}\n{}",
        o.stderr,
        o.stdout
    );
    // The one-shot report waits at most the connect deadline.
    let o = devices(&["devices"], sock.as_os_str());
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(o.elapsed < Duration::from_secs(5), "took {:?}", o.elapsed);
    assert!(
        o.stdout.contains("did not accept within 1 s"),
        "{}",
        o.stdout
    );
}

#[test]
fn a_spacenav_path_that_is_not_a_socket_is_named_as_such() {
    let f = Fixtures::new("spnav-kinds");
    let file = f.write("plain", "not a socket");
    let folder = f.0.join("folder");
    std::fs::create_dir_all(&folder).expect("folder");
    for (path, needle) in [
        (OsStr::new(&file), "a regular file, not a socket"),
        (folder.as_os_str(), "a folder, not a socket"),
        (OsStr::new(""), "SPNAV_SOCKET is set but empty"),
    ] {
        let o = devices(&["devices"], path);
        assert_eq!(o.code, Some(0), "{path:?}: {}", o.stderr);
        assert!(
            o.elapsed < Duration::from_secs(5),
            "{path:?}: {:?}",
            o.elapsed
        );
        assert!(o.stdout.contains(needle), "{path:?}: {}", o.stdout);
    }
}

/// The memory rule of the README: reading an accepted mesh file takes at most
/// [`MESH_MEMORY_FACTOR`] times its size plus [`MESH_MEMORY_BASE`] KiB of address space.
/// The worst case is a file of short face lines (`3 0 1 2`: 8 bytes, and a vector of its
/// own in the mesh, about 56 bytes with the allocator's).
const MESH_MEMORY_FACTOR: u64 = 24;
const MESH_MEMORY_BASE: u64 = 64 << 10;

/// An nOFF 4 strip of `n` vertices and `n - 2` triangles.
fn strip(n: usize) -> String {
    use std::fmt::Write as _;
    let mut s = format!("nOFF 4\n{n} {} 0\n", n - 2);
    for i in 0..n {
        let _ = writeln!(s, "{} {} {} {}", i % 7, i % 11, i % 13, i % 17);
    }
    for i in 0..n - 2 {
        let _ = writeln!(s, "3 {i} {} {}", i + 1, i + 2);
    }
    s
}

#[test]
fn reading_a_mesh_takes_memory_in_proportion_to_its_size() {
    let f = Fixtures::new("memory");
    // About 52 MB: 1.6 M vertices and triangles.
    let big = f.write("strip.off", &strip(1_600_000));
    let size_kib = std::fs::metadata(&big).expect("size").len() >> 10;
    let limit = MESH_MEMORY_FACTOR * size_kib + MESH_MEMORY_BASE;
    let o = run(&["mesh", "info", &big], &[], limit);
    assert_eq!(o.code, Some(0), "under {limit} KiB: {}", o.stderr);
    assert!(
        o.stdout
            .contains("1600000 vertices, 3199997 edges, 1599998 faces"),
        "{}",
        o.stdout
    );
    // The worst case: a million faces of one short line each (8 MB).
    let mut faces = String::from("nOFF 4\n4 1000000 0\n0 0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n");
    faces.push_str(&"3 0 1 2\n".repeat(1_000_000));
    let faces = f.write("faces.off", &faces);
    let size_kib = std::fs::metadata(&faces).expect("size").len() >> 10;
    let limit = MESH_MEMORY_FACTOR * size_kib + MESH_MEMORY_BASE;
    let o = run(&["mesh", "info", &faces], &[], limit);
    assert_eq!(o.code, Some(0), "under {limit} KiB: {}", o.stderr);
    assert!(o.stdout.contains("1000000 faces"), "{}", o.stdout);
    // 600 000 empty appearance blocks: skipped in a loop, not one nested call each.
    let blocks = format!(
        "OFF\n3 1 3\n{}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        "appearance {}\n".repeat(600_000)
    );
    let blocks = f.write("blocks.off", &blocks);
    let o = run(&["mesh", "info", &blocks], &[], CPU_MEMORY);
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    // 120 MB of one-character tokens: sniffing the format reads the first word only, so
    // the error comes in about the file's own size, where tokenising it all took 2.9 GB.
    let ones = f.0.join("ones.txt");
    std::fs::write(&ones, "1 ".repeat(60_000_000)).expect("ones");
    let ones = ones.display().to_string();
    let limit = 2 * (120_000_000 >> 10) + MESH_MEMORY_BASE;
    let o = run(&["mesh", "info", &ones], &[], limit);
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(
        o.stderr.contains("line 1: expected an OOGL keyword"),
        "{}",
        o.stderr
    );
    // One word as long as a file: refused by its length, not echoed.
    let word = f.write("word.off", &"7".repeat(5_000_000));
    let o = run(&["mesh", "info", &word], &[], CPU_MEMORY);
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(
        o.stderr.contains("a word of more than 4096 characters"),
        "{}",
        o.stderr
    );
    assert!(
        o.stderr.len() < 400,
        "the word is not echoed: {} bytes",
        o.stderr.len()
    );
}

#[test]
fn project_json_has_the_budget_of_its_files() {
    let o = run(
        &[
            "project",
            "--mesh",
            "x5x3x3x",
            "--projection",
            "stereographic",
            "--segments",
            "1024",
            "--json",
        ],
        &[],
        CPU_MEMORY,
    );
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(
        o.stderr
            .contains("more than the 4000000 allowed; --segments 137 or fewer fits this mesh"),
        "{}",
        o.stderr
    );
    assert!(o.stdout.is_empty(), "nothing half-written to stdout");
}

/// A one-second animation of the tesseract turning.
const KEYS: &str = r#"{"version": 1, "keyframes": [
  {"time": 0, "p": {"w": 1, "x": 0, "y": 0, "z": 0}, "q": {"w": 1, "x": 0, "y": 0, "z": 0}},
  {"time": 1, "p": {"w": 0.966, "x": -0.259, "y": 0, "z": 0}, "q": {"w": 0.966, "x": 0.259, "y": 0, "z": 0}}]}"#;

/// The width and height in a PNG's header.
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let b = std::fs::read(path).expect("png");
    let word = |i: usize| u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    (word(16), word(20))
}

fn spawn(args: &[&str]) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(args)
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn")
}

/// Waits for `child` at most the deadline; its exit code and standard error.
fn finish(mut child: std::process::Child) -> (Option<i32>, String) {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().expect("wait") {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut e, &mut err);
            }
            assert_eq!(s.signal(), None, "killed by a signal: {err}");
            return (s.code(), err);
        }
        assert!(
            start.elapsed() < DEADLINE,
            "still running after {DEADLINE:?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Everything in `dir` whose name says it is temporary or a lock.
fn leftovers(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .expect("list")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp") || n.ends_with(".old") || n.ends_with(".lock"))
        .collect()
}

#[test]
fn two_frame_exports_into_one_folder_never_mix() {
    if super::common::gpu::gpu_or_skip("two_frame_exports").is_none() {
        return;
    }
    let f = Fixtures::new("two-exports");
    let anim = f.write("a.anim.json", KEYS);
    let out = f.path("frames");
    let run_one = |size: &'static str| {
        spawn(&[
            "animate", &anim, "--fps", "30", "--width", size, "--height", size, "--quiet", "--out",
            &out,
        ])
    };
    let (a, b) = (run_one("64"), run_one("96"));
    let (ra, rb) = (finish(a), finish(b));
    let ok = [&ra, &rb].iter().filter(|r| r.0 == Some(0)).count();
    assert_eq!(ok, 1, "exactly one export wins: {ra:?} {rb:?}");
    let loser = if ra.0 == Some(0) { &rb } else { &ra };
    assert_eq!(loser.0, Some(1), "{loser:?}");
    assert!(
        loser.1.contains("another export") || loser.1.contains("already holds"),
        "the other is refused by name: {}",
        loser.1
    );
    let sizes: std::collections::BTreeSet<(u32, u32)> = std::fs::read_dir(&out)
        .expect("frames")
        .flatten()
        .map(|e| png_size(&e.path()))
        .collect();
    assert_eq!(sizes.len(), 1, "one size of frame only: {sizes:?}");
    assert!(leftovers(std::path::Path::new(&out)).is_empty());
}

#[test]
fn an_interrupted_export_leaves_no_temporary_file() {
    if super::common::gpu::gpu_or_skip("an_interrupted_export").is_none() {
        return;
    }
    let f = Fixtures::new("interrupt");
    let anim = f.write("a.anim.json", KEYS);
    let frames = f.0.join("frames");
    for (signal, code, target) in [
        ("TERM", 143, vec!["--gif", "x.gif"]),
        ("INT", 130, vec!["--out", "frames"]),
    ] {
        let mut args = vec![
            "animate", &anim, "--fps", "60", "--width", "640", "--height", "400", "--quiet",
        ];
        let target: Vec<String> = target
            .iter()
            .map(|t| {
                if t.starts_with("--") {
                    (*t).to_owned()
                } else {
                    f.path(t)
                }
            })
            .collect();
        args.extend(target.iter().map(String::as_str));
        let child = spawn(&args);
        // Interrupted while it writes: once its temporary file (or lock) is there.
        let start = Instant::now();
        while leftovers(&f.0).is_empty() && (!frames.is_dir() || leftovers(&frames).is_empty()) {
            assert!(
                start.elapsed() < DEADLINE,
                "no temporary file ever appeared"
            );
            std::thread::sleep(Duration::from_millis(5));
        }
        let sig = if signal == "TERM" {
            libc::SIGTERM
        } else {
            libc::SIGINT
        };
        super::common::signal(&child, sig);
        let (got, err) = finish(child);
        assert_eq!(got, Some(code), "SIG{signal} exits with {code}: {err}");
        assert!(
            leftovers(&f.0).is_empty(),
            "SIG{signal}: {:?}",
            leftovers(&f.0)
        );
        if frames.is_dir() {
            assert!(
                leftovers(&frames).is_empty(),
                "SIG{signal}: {:?}",
                leftovers(&frames)
            );
        }
        assert!(!f.0.join("x.gif").exists(), "no half GIF");
    }
}

/// `chattr +i` (or `-i`) on `path`; false where the file system cannot.
fn immutable(path: &std::path::Path, on: bool) -> bool {
    Command::new("chattr")
        .arg(if on { "+i" } else { "-i" })
        .arg(path)
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

#[test]
fn an_obj_and_its_mtl_are_replaced_together_or_not_at_all() {
    let f = Fixtures::new("obj-pair");
    let obj = f.write("y.obj", "the user's obj");
    let mtl = f.write("y.mtl", "the user's mtl");
    for locked in [&obj, &mtl] {
        let locked = std::path::Path::new(locked);
        if !immutable(locked, true) {
            eprintln!(
                "\n!!!!! SKIPPED the OBJ/MTL pair check: chattr +i does not work here !!!!!\n"
            );
            return;
        }
        let o = run(
            &["project", "--mesh", "tesseract", "-o", &obj],
            &[],
            CPU_MEMORY,
        );
        immutable(locked, false);
        assert_eq!(o.code, Some(1), "{}", o.stderr);
        assert!(o.stderr.contains("cannot write"), "{}", o.stderr);
        assert_eq!(
            std::fs::read_to_string(&obj).expect("obj"),
            "the user's obj"
        );
        assert_eq!(
            std::fs::read_to_string(&mtl).expect("mtl"),
            "the user's mtl"
        );
        assert!(leftovers(&f.0).is_empty(), "{:?}", leftovers(&f.0));
    }
    // And with nothing in the way both are written, the MTL named without spaces.
    let spaced = f.path("my model.obj");
    let o = run(
        &["project", "--mesh", "tesseract", "-o", &spaced],
        &[],
        CPU_MEMORY,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    let text = std::fs::read_to_string(&spaced).expect("obj");
    assert!(text.contains("\nmtllib my_model.mtl\n"), "{}", &text[..80]);
    assert!(f.0.join("my_model.mtl").is_file());
}

#[test]
fn a_symlink_destination_is_written_through_to_its_target() {
    let f = Fixtures::new("symlink");
    let real = f.write("real.4off", "old");
    let link = f.0.join("link.4off");
    std::os::unix::fs::symlink("real.4off", &link).expect("symlink");
    let o = run(
        &[
            "mesh",
            "export",
            "tesseract",
            "-o",
            &link.display().to_string(),
        ],
        &[],
        CPU_MEMORY,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(
        std::fs::symlink_metadata(&link)
            .expect("link")
            .file_type()
            .is_symlink(),
        "the link stays a link"
    );
    assert!(
        std::fs::read_to_string(&real)
            .expect("target")
            .starts_with("4OFF")
    );
    // A dangling link makes its target.
    let dangling = f.0.join("dangling.4off");
    std::os::unix::fs::symlink("made.4off", &dangling).expect("symlink");
    let o = run(
        &[
            "mesh",
            "export",
            "5-cell",
            "-o",
            &dangling.display().to_string(),
        ],
        &[],
        CPU_MEMORY,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(f.0.join("made.4off").is_file());
    assert!(leftovers(&f.0).is_empty());
}

/// Inputs that were accepted in silence, and messages that were wrong: each now a clear
/// refusal naming the value and its valid range, or a correct result.
#[test]
fn silent_accepts_are_refused_by_name() {
    let f = Fixtures::new("silent");
    let anim = f.write("a.anim.json", KEYS);
    let far_keys = f.write(
        "far.anim.json",
        &KEYS.replace("\"time\": 1,", "\"time\": 1e15,"),
    );
    let png = f.path("x.png");
    let off = f.path("r.off");
    let stl = f.path("x.stl");
    let obj = f.path("t.obj");
    let gif = f.path("x.gif");
    let bad_off = f.write(
        "bad.4off",
        "4OFF\n4 4 6 1\n0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n4 0 1 2 3\n",
    );
    let zero_p = f.write(
        "zero.anim.json",
        &KEYS.replacen("\"p\": {\"w\": 1,", "\"p\": {\"w\": 0,", 1),
    );
    let squares = f.write("big.off", "nOFF 4\n2 0 0\n2e19 0 0 0\n1 0 0 0\n");
    let five = f.write("five.off", "nOFF 4\n1 0 0\n0 0 0 1 7\n");
    let tiny = f.write("tiny.off", "nOFF 4\n2 0 0\n1e-23 0 0 0\n0 1e-23 0 0\n");
    let gpu = super::common::gpu::gpu_or_skip("silent_accepts").is_some();
    let cases: Vec<(Vec<&str>, bool, &str)> = vec![
        (
            vec![
                "render",
                "--stereo",
                "side-by-side",
                "--width",
                "801",
                "-o",
                &png,
            ],
            true,
            "--stereo side-by-side needs an even --width of 2 or more (each eye gets half), got 801: use 800 or 802",
        ),
        (
            vec![
                "render",
                "--stereo",
                "cross-eye",
                "--width",
                "3",
                "-o",
                &png,
            ],
            true,
            "needs an even --width",
        ),
        (
            vec!["animate", &anim, "--fps", "1000", "--gif", &gif, "--quiet"],
            true,
            "a GIF plays 0.00153 to 100 fps (its frame delays are whole hundredths of a second, at most 655 s), got 1000",
        ),
        (
            vec!["animate", &anim, "--fps", "0.001", "--gif", &gif, "--quiet"],
            true,
            "got 0.001; export PNG frames or an MP4 for slower ones",
        ),
        (
            vec!["mesh", "info", "torus-knot:2,4"],
            false,
            "torus-knot:2,4: p and q must be coprime (they share the factor 2)",
        ),
        (
            vec!["project", "--tube-radius", "1e-30", "-o", &obj],
            false,
            "the tube radius takes 0.0001 to 10 (the object's radius is about 1), got 1e-30",
        ),
        (
            vec![
                "render",
                "--mesh",
                "x3o3o3o",
                "--hide-type",
                "5",
                "-o",
                &png,
            ],
            true,
            "--hide-type 5: x3o3o3o has 1 cell type (0 only)",
        ),
        (
            vec![
                "render",
                "--mesh",
                "torus-knot:2,3",
                "--hide-type",
                "0",
                "-o",
                &png,
            ],
            true,
            "has no cell types to hide",
        ),
        (
            vec!["mesh", "export", "tesseract", "-o", &stl],
            false,
            "\"x.stl\" names no 4D mesh format: use .4off or .off",
        ),
        (
            vec!["render", "-o", &off],
            false,
            "render writes a PNG picture; give a file name ending in .png",
        ),
        (
            vec!["mesh", "info", "x3o3o3o *a"],
            false,
            "*a starts no branch: a virtual node is followed by a branch label and a node",
        ),
        (
            vec!["mesh", "info", "x3o3o*b*b3o"],
            false,
            "*b starts no branch",
        ),
        (
            vec!["keyframes", "sample", &far_keys],
            false,
            "keyframe 1: time 1e15 s is beyond ±1e7 s",
        ),
        // An nOFF 4 vertex line of 5 numbers, through the reader every file goes through.
        (
            vec!["mesh", "info", &five],
            false,
            "line 3: vertex 0 has 5 numbers; a 4D OFF vertex has exactly 4 coordinates",
        ),
        // Messages fixed at their root.
        (
            vec!["keyframes", "sample", &zero_p],
            false,
            "keyframe 0: the quaternion p is zero, so it has no direction to normalise",
        ),
        (
            vec!["mesh", "info", &bad_off],
            false,
            "line 3: vertex 0 has 3 numbers; a 4D OFF vertex has exactly 4 coordinates",
        ),
        (
            vec!["render", "--blend", "1e308", "-o", &png],
            false,
            "invalid value '1e308' for '--blend <BLEND>': beyond the largest 32-bit number (±3.4e38)",
        ),
        (
            vec![
                "render",
                "--blend",
                "2.50000000000000000000000000000000000000000000001",
                "-o",
                &png,
            ],
            false,
            "--blend 2.5 is outside its range 0..=2",
        ),
        (
            vec!["mesh", "info", "x5/2.0o3o3o"],
            false,
            "is not a node (x or o)",
        ),
        (
            vec!["mesh", "info", "duoprism:5/2,3"],
            false,
            "\"5/2\" is not a whole number",
        ),
        (
            vec!["mesh", "info", "duoprism:99999999999,99999999999"],
            false,
            "would have more than 18446744073709551615 vertices",
        ),
        (
            vec!["mesh", "info", &squares],
            false,
            "vertex 0 has the coordinate 2e19, whose square overflows 32-bit floats",
        ),
        (
            vec!["mesh", "info", &tiny],
            false,
            "the largest coordinate is 1e-23, whose square underflows 32-bit floats to 0",
        ),
    ];
    for (args, needs_gpu, needle) in cases {
        if needs_gpu && !gpu {
            continue;
        }
        let memory = if needs_gpu { 4 << 20 } else { CPU_MEMORY };
        let o = run(&args, &[], memory);
        assert_eq!(o.code, Some(1), "{args:?}: {}", o.stderr);
        assert!(
            o.stderr.contains(needle),
            "{args:?}: lacks {needle:?}:\n{}",
            o.stderr
        );
        // Said once: no message repeats itself down its chain.
        let first = o.stderr.lines().next().unwrap_or("");
        assert_eq!(
            first.matches(needle).count(),
            1,
            "{args:?}: repeats itself: {first}"
        );
        assert!(!o.stderr.contains("No such file"), "{args:?}: {}", o.stderr);
    }
}

#[test]
fn errors_name_their_source_and_no_internal_path() {
    let f = Fixtures::new("sources");
    let anim = f.write(
        "a.anim.json",
        &KEYS.replacen(
            "{\"version\": 1,",
            "{\"version\": 1, \"mesh\": \"missing.4off\",",
            1,
        ),
    );
    let gif = f.path("x.gif");
    let o = run(&["animate", &anim, "--gif", &gif, "--quiet"], &[], 4 << 20);
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(
        o.stderr
            .contains(&format!("the mesh of animation file {anim}")),
        "{}",
        o.stderr
    );
    // No display: the fix, not a path inside the cargo registry.
    let out = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .stdin(Stdio::null())
        .output()
        .expect("spawn");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("there is no display"), "{err}");
    assert!(err.contains("xvfb-run -a hyperarc"), "{err}");
    assert!(!err.contains(".cargo") && !err.contains(".rs:"), "{err}");
}

/// An odd-size MP4 is padded to even sizes (H.264's 4:2:0 needs them), and the message
/// names the size written. A stand-in ffmpeg on PATH takes the frames.
#[test]
fn an_odd_size_mp4_names_its_padded_size() {
    if super::common::gpu::gpu_or_skip("an_odd_size_mp4").is_none() {
        return;
    }
    use std::os::unix::fs::PermissionsExt;
    let f = Fixtures::new("mp4");
    let bin = f.0.join("bin");
    std::fs::create_dir_all(&bin).expect("bin");
    let ffmpeg = bin.join("ffmpeg");
    std::fs::write(
        &ffmpeg,
        "#!/bin/sh\n[ \"$1\" = -version ] && exit 0\ncat > /dev/null\nfor a; do last=$a; done\necho mp4 > \"$last\"\n",
    )
    .expect("stand-in");
    std::fs::set_permissions(&ffmpeg, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    let anim = f.write("a.anim.json", KEYS);
    let mp4 = f.path("x.mp4");
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let o = run(
        &[
            "animate", &anim, "--fps", "4", "--width", "65", "--height", "47", "--mp4", &mp4,
            "--quiet",
        ],
        &[("PATH", OsStr::new(&path))],
        4 << 20,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(
        o.stdout
            .contains("(66×48, padded from 65×47 to even sizes for H.264, 4 fps)"),
        "{}",
        o.stdout
    );
    assert!(std::path::Path::new(&mp4).is_file());
    assert!(leftovers(&f.0).is_empty());
}
