//! The hostile suite: bad input of every class the CLI and the readers can be handed,
//! run through the real binary. For each input it asserts no panic and no abort (the exit
//! status is 1, or 141 for a closed pipe, never 101 or a signal), an exit within
//! [`DEADLINE`], memory under a stated bound (an address-space limit: [`CPU_MEMORY`] for
//! commands without a GPU, [`GPU_MEMORY`] with one, which Mesa's JIT needs more of), a
//! message that names the problem, and destinations left as they were.

#[path = "../common/mod.rs"]
mod common;
mod round2;

use std::io::Write;
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Every case must end within this (a debug build on 2 cores).
const DEADLINE: Duration = Duration::from_secs(30);

/// Address-space limit for commands that need no GPU, KiB (1 GiB).
const CPU_MEMORY: u64 = 1 << 20;

/// Address-space limit for commands that open a GPU, KiB (4 GiB; lavapipe needs ~2).
const GPU_MEMORY: u64 = 4 << 20;

/// What a case must end with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum End {
    /// Status 1 with a message on stderr holding the needle.
    Fails(&'static str),
    /// Status 0, stderr holding the needle ("" for anything).
    Works(&'static str),
}

struct Case {
    name: &'static str,
    args: Vec<String>,
    end: End,
    gpu: bool,
}

fn case(name: &'static str, args: &[&str], end: End) -> Case {
    Case {
        name,
        args: args.iter().map(|s| (*s).to_owned()).collect(),
        end,
        gpu: matches!(args.first(), Some(&("render" | "animate" | "bench"))),
    }
}

struct Outcome {
    status: Option<i32>,
    signal: Option<i32>,
    stderr: String,
    elapsed: Duration,
}

/// Runs the binary with `args` under an address-space limit, killing it at the deadline.
fn run_limited(args: &[String], memory_kib: u64, stdout: Stdio) -> Outcome {
    use std::os::unix::process::ExitStatusExt;
    let bin = env!("CARGO_BIN_EXE_hyperarc");
    let runtime = std::env::temp_dir().join("hyperarc-hostile-runtime");
    let _ = std::fs::create_dir_all(&runtime);
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {memory_kib} && exec \"$0\" \"$@\""))
        .arg(bin)
        .args(args)
        .env("XDG_RUNTIME_DIR", &runtime)
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut stderr = child.stderr.take().expect("stderr");
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut stderr, &mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break Some(s);
        }
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let elapsed = start.elapsed();
    let stderr = reader.join().unwrap_or_default();
    Outcome {
        status: status.and_then(|s| s.code()),
        signal: status.and_then(|s| s.signal()),
        stderr,
        elapsed,
    }
}

fn check(c: &Case) {
    if c.gpu && common::gpu::gpu_or_skip(c.name).is_none() {
        return;
    }
    let memory = if c.gpu { GPU_MEMORY } else { CPU_MEMORY };
    let o = run_limited(&c.args, memory, Stdio::null());
    let what = format!("{}: {:?}\n{}", c.name, c.args, o.stderr);
    assert!(
        o.elapsed < DEADLINE,
        "{what}: still running after {DEADLINE:?}"
    );
    assert_eq!(
        o.signal, None,
        "{what}: killed by a signal (abort, overflow, memory)"
    );
    assert!(!o.stderr.contains("panicked"), "{what}: panicked");
    assert!(
        !o.stderr.contains(".tmp"),
        "{what}: a temporary path in the message"
    );
    match c.end {
        End::Fails(needle) => {
            assert_eq!(o.status, Some(1), "{what}: status");
            assert!(o.stderr.contains(needle), "{what}: lacks {needle:?}");
            assert!(o.stderr.len() < 2000, "{what}: the message runs on");
        }
        End::Works(needle) => {
            assert_eq!(o.status, Some(0), "{what}: status");
            assert!(o.stderr.contains(needle), "{what}: lacks {needle:?}");
        }
    }
}

/// A folder of hostile fixtures, removed at the end.
struct Fixtures(PathBuf);

impl Fixtures {
    fn new(tag: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("hyperarc-hostile-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("fixtures");
        Self(dir)
    }

    fn path(&self, name: &str) -> String {
        self.0.join(name).display().to_string()
    }

    fn write(&self, name: &str, text: &str) -> String {
        std::fs::write(self.0.join(name), text).expect("fixture");
        self.path(name)
    }

    fn fifo(&self, name: &str) -> String {
        let p = self.path(name);
        let ok = Command::new("mkfifo").arg(&p).status().expect("mkfifo");
        assert!(ok.success(), "mkfifo {p}");
        p
    }
}

impl Drop for Fixtures {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const TESSERACT_KEYS: &str = r#"{"version": 1, "keyframes": [
  {"time": 0, "p": {"w": 1, "x": 0, "y": 0, "z": 0}, "q": {"w": 1, "x": 0, "y": 0, "z": 0}},
  {"time": 1, "p": {"w": 0.966, "x": -0.259, "y": 0, "z": 0}, "q": {"w": 0.966, "x": 0.259, "y": 0, "z": 0}}]}"#;

#[test]
fn destinations_that_are_not_regular_files_are_refused_and_left_alone() {
    let f = Fixtures::new("dest");
    let full = f.path("myfull");
    std::os::unix::fs::symlink("/dev/full", &full).expect("symlink");
    let fifo = f.fifo("pipe.out");
    let dir = f.path("a-folder");
    std::fs::create_dir(&dir).expect("dir");
    let anim = f.write("a.anim.json", TESSERACT_KEYS);
    let kept = f.write("kept.4off", "precious");
    let missing = f.path("no/such/folder/x.4off");
    let cases = [
        case(
            "export onto a device",
            &["mesh", "export", "tesseract", "-o", &full],
            End::Fails("character device"),
        ),
        case(
            "export onto a FIFO",
            &["mesh", "export", "tesseract", "-o", &fifo],
            End::Fails("FIFO"),
        ),
        case(
            "export onto a folder",
            &["mesh", "export", "tesseract", "-o", &dir],
            End::Fails("directory"),
        ),
        case(
            "export into a missing folder",
            &["mesh", "export", "tesseract", "-o", &missing],
            End::Fails("does not exist"),
        ),
        case(
            "a failed export keeps the file",
            &["mesh", "export", "no-such-mesh", "-o", &kept],
            End::Fails("unknown mesh"),
        ),
        case(
            "render onto a device",
            &["render", "-o", &full],
            End::Fails("character device"),
        ),
        case(
            "render onto a FIFO",
            &["render", "-o", &fifo],
            End::Fails("FIFO"),
        ),
        case(
            "GIF onto a device",
            &["animate", &anim, "--gif", &full],
            End::Fails("character device"),
        ),
        case(
            "MP4 onto a FIFO",
            &["animate", &anim, "--mp4", &fifo],
            End::Fails("FIFO"),
        ),
    ];
    for c in &cases {
        check(c);
    }
    assert_eq!(
        std::fs::read_link(&full).expect("still a link"),
        Path::new("/dev/full")
    );
    assert!(
        std::fs::metadata(&fifo)
            .expect("fifo")
            .file_type()
            .is_fifo()
    );
    assert!(Path::new(&dir).is_dir());
    assert_eq!(std::fs::read_to_string(&kept).expect("kept"), "precious");
    let leftovers: Vec<_> = std::fs::read_dir(&f.0)
        .expect("list")
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn sizes_and_meshes_beyond_the_limits_are_refused_before_allocating() {
    let f = Fixtures::new("sizes");
    let out = f.path("out.png");
    let anim = f.write("a.anim.json", TESSERACT_KEYS);
    let gif = f.path("x.gif");
    let cases = [
        case(
            "8193 × 8192",
            &["render", "--width", "8193", "--height", "8192", "-o", &out],
            End::Fails("million pixels"),
        ),
        case(
            "16384 × 16384",
            &[
                "render", "--width", "16384", "--height", "16384", "-o", &out,
            ],
            End::Fails("million pixels"),
        ),
        case(
            "a side over the adapter's",
            &["render", "--width", "100000", "--height", "8", "-o", &out],
            End::Fails("each side must be 1 to"),
        ),
        case(
            "animate the same size",
            &[
                "animate", &anim, "--width", "16384", "--height", "16384", "--gif", &gif,
            ],
            End::Fails("million pixels"),
        ),
        // Its cell layers (448 pq bytes) pass a 256 MiB buffer: drawn without them, said so.
        case(
            "cells too large for the GPU",
            &[
                "render",
                "--mesh",
                "duoprism:800,800",
                "--width",
                "64",
                "--height",
                "64",
                "-o",
                &out,
            ],
            End::Works("cells do not fit"),
        ),
        case(
            "hopf latitude 10⁹",
            &["mesh", "info", "hopf:latitude,1000000000"],
            End::Fails("would have"),
        ),
        case(
            "hopf grid 10⁵",
            &["mesh", "info", "hopf:grid,100000"],
            End::Fails("would have"),
        ),
        case(
            "torus knot 10⁹",
            &["mesh", "info", "torus-knot:1000000000,1"],
            End::Fails("would have"),
        ),
        case(
            "bench NaN",
            &["bench", "--seconds", "NaN"],
            End::Fails("invalid value 'NaN' for '--seconds <SECONDS>': not a finite number"),
        ),
        case(
            "bench inf",
            &["bench", "--seconds", "inf"],
            End::Fails("'inf' for '--seconds <SECONDS>': not a finite number"),
        ),
        case(
            "bench negative",
            &["bench", "--seconds=-1", "--meshes-only"],
            End::Fails("outside"),
        ),
        case(
            "bench forever",
            &["bench", "--seconds", "1e9"],
            End::Fails("outside"),
        ),
    ];
    for c in &cases {
        check(c);
    }
    assert!(!Path::new(&gif).exists());
}

#[test]
fn inputs_that_never_end_or_block_are_refused_at_once() {
    let f = Fixtures::new("streams");
    let fifo = f.fifo("mesh.4off");
    let scene_fifo = f.fifo("scene.json");
    let zero_list = f.write("zero.list", "LIST { < /dev/zero }\n");
    let random_list = f.write("random.list", "LIST { < /dev/urandom }\n");
    // Each level includes the next twice: 2²⁰ objects if followed.
    for level in 0..20 {
        f.write(
            &format!("fan{level}.list"),
            &format!(
                "LIST {{ < fan{n}.list }} {{ < fan{n}.list }}\n",
                n = level + 1
            ),
        );
    }
    f.write("fan20.list", "SKEL 1 1\n0 0 1\n1 0\n");
    let fan = f.path("fan0.list");
    let big = f.path("big.4off");
    std::fs::File::create(&big)
        .and_then(|file| file.set_len(300 << 20))
        .expect("sparse file");
    let out = f.path("x.png");
    let gif = f.path("x.gif");
    let cases = [
        case(
            "sample /dev/zero",
            &["keyframes", "sample", "/dev/zero"],
            End::Fails("character device"),
        ),
        case(
            "scene /dev/zero",
            &["render", "--scene", "/dev/zero", "-o", &out],
            End::Fails("character device"),
        ),
        case(
            "animate /dev/zero",
            &["animate", "/dev/zero", "--gif", &gif],
            End::Fails("character device"),
        ),
        case(
            "list of /dev/zero",
            &["mesh", "info", &zero_list],
            End::Fails("character device"),
        ),
        case(
            "list of /dev/urandom",
            &["mesh", "info", &random_list],
            End::Fails("character device"),
        ),
        case(
            "a FIFO as a mesh",
            &["mesh", "info", &fifo],
            End::Fails("FIFO"),
        ),
        case(
            "a FIFO as a scene",
            &["render", "--scene", &scene_fifo, "-o", &out],
            End::Fails("FIFO"),
        ),
        case(
            "exponential fan-out",
            &["mesh", "info", &fan],
            End::Fails("more than 100000 objects"),
        ),
        case(
            "a 300 MB file",
            &["mesh", "info", &big],
            End::Fails("over the limit"),
        ),
    ];
    for c in &cases {
        check(c);
    }
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let f = Fixtures::new("deep");
    let braces = f.write(
        "deep.list",
        &format!(
            "{}SKEL 1 1\n0 0 1\n1 0\n{}",
            "{ LIST ".repeat(5000),
            "}".repeat(5000)
        ),
    );
    let frames = f.write(
        "deep.frm",
        &format!(
            "{}SKEL 1 1\n0 0 1\n1 0\n{}",
            "FRAMES 1 { ".repeat(3000),
            "}".repeat(3000)
        ),
    );
    let json = f.write(
        "deep.json",
        &format!("{}{}", "[".repeat(100_000), "]".repeat(100_000)),
    );
    let out = f.path("x.png");
    for c in [
        case(
            "5000 nested lists",
            &["mesh", "info", &braces],
            End::Fails("nested more than 64"),
        ),
        case(
            "3000 nested frames",
            &["mesh", "info", &frames],
            End::Fails("nested more than 64"),
        ),
        case(
            "deep JSON",
            &["render", "--scene", &json, "-o", &out],
            End::Fails("recursion limit"),
        ),
    ] {
        check(&c);
    }
}

#[test]
fn nonsense_values_name_the_value_and_its_range() {
    let f = Fixtures::new("nonsense");
    let out = f.path("x.png");
    let good = TESSERACT_KEYS;
    let empty = f.write("empty.anim.json", r#"{"version": 1, "keyframes": []}"#);
    let v0 = f.write("v0.json", r#"{"version": 0, "mesh": "tesseract"}"#);
    let typo = f.write(
        "typo.anim.json",
        &good.replace(
            r#""version": 1,"#,
            r#""version": 1, "interpolaton": "slerp","#,
        ),
    );
    let scene_typo = f.write(
        "typo.json",
        r#"{"mesh": "tesseract", "style": {"edge_widht": 3}}"#,
    );
    let anim = f.write("a.anim.json", good);
    let fov0 = f.write("fov0.json", r#"{"camera": {"fov_deg": 0}}"#);
    let fov180 = f.write("fov180.json", r#"{"camera": {"fov_deg": 180}}"#);
    let same = f.write(
        "same.4off",
        "4OFF\n4 1 0 0\n1 1 1 1\n1 1 1 1\n1 1 1 1\n1 1 1 1\n3 0 1 2\n",
    );
    let zero = f.write(
        "zero.4off",
        "4OFF\n3 1 3 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n3 0 1 2\n",
    );
    let repeat = f.write(
        "repeat.4off",
        "4OFF\n3 1 0 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 0 0\n",
    );
    let huge = f.write(
        "huge.4off",
        "4OFF\n3 1 3 0\n3e38 3e38 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
    );
    let unclosed = f.write("open.list", "LIST { SKEL 1 1\n0 0 1\n1 0\n");
    let extra = f.write(
        "extra.frm",
        "FRAMES 1\n{ SKEL 1 1\n0 0 1\n1 0 }\n{ SKEL 1 1\n0 0 1\n1 0 }\n",
    );
    let cases = [
        case(
            "--blend 5",
            &["render", "--blend", "5", "-o", &out],
            End::Fails("--blend 5 is outside its range 0..=2"),
        ),
        case(
            "--face-opacity 2",
            &["render", "--face-opacity", "2", "-o", &out],
            End::Fails("--face-opacity 2 is outside"),
        ),
        case(
            "--eye-distance -3",
            &["render", "--eye-distance=-3", "-o", &out],
            End::Fails("--eye-distance -3 is outside"),
        ),
        case(
            "--shrink -1",
            &["render", "--shrink=-1", "-o", &out],
            End::Fails("--shrink -1 is outside"),
        ),
        case(
            "--vertex-size 1e30",
            &["render", "--vertex-size", "1e30", "-o", &out],
            End::Fails("--vertex-size"),
        ),
        case(
            "field of view 0",
            &["render", "--scene", &fov0, "-o", &out],
            End::Fails("camera.fov_deg 0 is outside"),
        ),
        case(
            "field of view 180",
            &["render", "--scene", &fov180, "-o", &out],
            End::Fails("camera.fov_deg 180"),
        ),
        case(
            "--angle 1e300",
            &["rotation", "--plane", "xw", "--angle", "1e300"],
            End::Fails("±1000000°"),
        ),
        case(
            "no keyframes to sample",
            &["keyframes", "sample", &empty],
            End::Fails("no keyframes"),
        ),
        case(
            "version 0",
            &["render", "--scene", &v0, "-o", &out],
            End::Fails("version 0 is not valid"),
        ),
        case(
            "a misspelt animation field",
            &["keyframes", "sample", &typo],
            End::Fails("unknown field `interpolaton`"),
        ),
        case(
            "a misspelt scene field",
            &["render", "--scene", &scene_typo, "-o", &out],
            End::Fails("unknown field `edge_widht`"),
        ),
        case(
            "an animation as a scene",
            &["render", "--scene", &anim, "-o", &out],
            End::Fails("this is an animation file"),
        ),
        case(
            "identical vertices",
            &["mesh", "info", &same],
            End::Fails("circumradius 0"),
        ),
        case(
            "all at the origin",
            &["mesh", "info", &zero],
            End::Fails("circumradius 0"),
        ),
        case(
            "a face 3 0 0 0",
            &["mesh", "info", &repeat],
            End::Fails("twice"),
        ),
        case(
            "overflowing coordinates",
            &["mesh", "info", &huge],
            End::Fails("overflows"),
        ),
        case(
            "an unclosed brace",
            &["mesh", "info", &unclosed],
            End::Fails("never closed"),
        ),
        case(
            "more frames than said",
            &["mesh", "info", &extra],
            End::Fails("more entries follow"),
        ),
        case(
            "x2o2o2o",
            &["mesh", "info", "x2o2o2o"],
            End::Fails("lower-dimensional"),
        ),
        case(
            "x3o3o2o",
            &["mesh", "info", "x3o3o2o"],
            End::Fails("lower-dimensional"),
        ),
        case(
            "--reading for a built-in",
            &["mesh", "info", "tesseract", "--reading", "homogeneous"],
            End::Fails("built-in mesh"),
        ),
        case(
            "--slice NaN",
            &["render", "--slice", "NaN", "-o", &out],
            End::Fails("invalid value 'NaN' for '--slice <H>': not a finite number"),
        ),
        case(
            "slice --offset inf",
            &["slice", "--offset", "inf"],
            End::Fails("not a finite number"),
        ),
        case(
            "--cull 3",
            &["render", "--cull", "3", "-o", &out],
            End::Fails("--cull 3 is outside its range -1..=1"),
        ),
        case(
            "an empty --w-range",
            &["render", "--w-range", "0.5", "0.1", "-o", &out],
            End::Fails("is empty"),
        ),
        case(
            "a zero --light",
            &["render", "--light", "0", "0", "0", "0", "-o", &out],
            End::Fails("not a direction"),
        ),
        case(
            "--specular 2",
            &["render", "--specular", "2", "-o", &out],
            End::Fails("--specular 2 is outside"),
        ),
    ];
    for c in &cases {
        check(c);
    }
    assert!(!Path::new(&out).exists(), "no render was written");
}

#[test]
fn exports_are_atomic_and_do_not_mix_old_frames() {
    let f = Fixtures::new("atomic");
    let anim = f.write("a.anim.json", TESSERACT_KEYS);
    let partial = f.write("x.partial.gif", "the user's own file");
    let gif = f.path("x.gif");
    let frames = f.path("frames");
    std::fs::create_dir(&frames).expect("dir");
    std::fs::write(Path::new(&frames).join("old.png"), "old").expect("old frame");
    let small = ["--width", "32", "--height", "24", "--fps", "4", "--quiet"];
    let with = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<&str> = vec!["animate", &anim];
        v.extend_from_slice(&small);
        v.extend_from_slice(extra);
        v.iter().map(|s| (*s).to_owned()).collect()
    };
    let mut gif_case = case("a GIF beside the user's .partial.gif", &[], End::Works(""));
    gif_case.args = with(&["--gif", &gif]);
    gif_case.gpu = true;
    check(&gif_case);
    assert_eq!(
        std::fs::read_to_string(&partial).expect("kept"),
        "the user's own file"
    );
    assert!(std::fs::metadata(&gif).expect("gif").len() > 100);
    let mut mixed = case(
        "frames into a folder with files",
        &[],
        End::Fails("already holds 1 entries"),
    );
    mixed.args = with(&["--out", &frames]);
    mixed.gpu = true;
    check(&mixed);
    let mut forced = case("frames with --force", &[], End::Works(""));
    forced.args = with(&["--out", &frames, "--force"]);
    forced.gpu = true;
    check(&forced);
    let names: Vec<String> = std::fs::read_dir(&f.0)
        .expect("list")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names.iter().all(|n| !n.contains(".tmp")),
        "temporary files left: {names:?}"
    );
}

#[test]
fn messages_are_plain() {
    let f = Fixtures::new("messages");
    let out = f.path("x.png");
    let wrong_type = f.write("t.json", r#"{"mesh": 5}"#);
    let array = f.write("array.json", "[1, 2]");
    let orientation = f.write("o.json", r#"{"orientation": 5}"#);
    let nul = f.write(
        "nul.4off",
        "4OFF\n3 1 3 0\n0 0 0 1\n1 0\u{0} 0 0\n0 1 0 0\n3 0 1 2\n",
    );
    let nan_color = f.write(
        "c.4off",
        "4OFF\n3 1 3 0\n0 0 0 1\n1 0 0 0\n0 1 0 0\n3 0 1 2 NaN 0 0\n",
    );
    let big = f.write(
        "big.4off",
        "4OFF\n3 1 3 0\n1e300 0 0 1\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
    );
    let bom = f.write(
        "bom.4off",
        "\u{feff}4OFF\n3 1 3 0\n0 0 0 1\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
    );
    std::fs::write(
        f.0.join("latin1.4off"),
        b"4OFF\n# caf\xe9\n3 1 3 0\n0 0 0 1\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
    )
    .expect("latin-1 fixture");
    let latin1 = f.path("latin1.4off");
    let long_name = "x".repeat(100_000);
    let missing = f.path("dir/x.skel");
    let cases = [
        case(
            "a wrong type",
            &["render", "--scene", &wrong_type, "-o", &out],
            End::Fails("invalid type"),
        ),
        case(
            "not an object",
            &["render", "--scene", &array, "-o", &out],
            End::Fails("must be a JSON object"),
        ),
        case(
            "no Rust type names",
            &["render", "--scene", &orientation, "-o", &out],
            End::Fails("expected an object"),
        ),
        case("a NUL byte", &["mesh", "info", &nul], End::Fails("line 4")),
        case(
            "a NaN colour",
            &["mesh", "info", &nan_color],
            End::Fails("line 6"),
        ),
        case("1e300", &["mesh", "info", &big], End::Fails("too large")),
        case("a byte-order mark", &["mesh", "info", &bom], End::Works("")),
        case(
            "a Latin-1 comment",
            &["mesh", "info", &latin1],
            End::Works(""),
        ),
        case(
            "a 100 KB name",
            &["mesh", "info", &long_name],
            End::Fails("100000 characters"),
        ),
        case(
            "a missing file",
            &["mesh", "info", &missing],
            End::Fails("No such file"),
        ),
    ];
    for c in &cases {
        check(c);
    }
    // serde's message appears once, not twice.
    let o = run_limited(&cases[0].args, GPU_MEMORY, Stdio::null());
    assert_eq!(o.stderr.matches("invalid type").count(), 1, "{}", o.stderr);
    let o = run_limited(&cases[2].args, GPU_MEMORY, Stdio::null());
    assert!(!o.stderr.contains("struct"), "{}", o.stderr);
}

#[test]
fn a_scenes_mesh_is_read_beside_it_and_its_errors_name_the_scene() {
    let f = Fixtures::new("scene-mesh");
    let sub = f.0.join("models");
    std::fs::create_dir(&sub).expect("dir");
    std::fs::write(
        sub.join("t.4off"),
        hyperarc::mesh::write_4off(&hyperarc::mesh::tesseract()),
    )
    .expect("mesh");
    let good = f.write("good.json", r#"{"mesh": "models/t.4off"}"#);
    let bad = f.write("bad.json", r#"{"mesh": "models/none.4off"}"#);
    let out = f.path("x.png");
    // Run from elsewhere: the path is the scene's, not the working folder's.
    let args = |scene: &str| {
        vec![
            "render".to_owned(),
            "--scene".into(),
            scene.into(),
            "-o".into(),
            out.clone(),
            "--width".into(),
            "32".into(),
            "--height".into(),
            "24".into(),
        ]
    };
    let mut ok = case("relative to the scene", &[], End::Works(""));
    ok.args = args(&good);
    ok.gpu = true;
    check(&ok);
    let mut named = case("the scene named", &[], End::Fails("bad.json"));
    named.args = args(&bad);
    named.gpu = true;
    check(&named);
}

#[test]
fn a_closed_or_full_standard_output_ends_cleanly() {
    // A reader that went away: status 141, no message (as Unix tools do).
    let (reader, writer) = std::io::pipe().expect("pipe");
    drop(reader);
    let args: Vec<String> = ["mesh", "info", "120-cell"]
        .iter()
        .map(|s| (*s).to_owned())
        .collect();
    let o = run_limited(&args, CPU_MEMORY, Stdio::from(writer));
    assert_eq!(o.signal, None, "{}", o.stderr);
    assert_eq!(o.status, Some(141), "{}", o.stderr);
    assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    // A full disk: a message and status 1.
    for args in [
        vec!["rotation", "--plane", "xw", "--angle", "30"],
        vec!["mesh", "info", "24-cell", "--json"],
    ] {
        let args: Vec<String> = args.iter().map(|s| (*s).to_owned()).collect();
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full");
        let o = run_limited(&args, CPU_MEMORY, Stdio::from(full));
        assert_eq!(o.status, Some(1), "{args:?}: {}", o.stderr);
        assert!(
            o.stderr.contains("cannot write to standard output"),
            "{args:?}: {}",
            o.stderr
        );
        assert!(!o.stderr.contains("panicked"), "{args:?}: {}", o.stderr);
    }
    // A closed or full standard error: the error is still an exit status, never a panic.
    let bin = env!("CARGO_BIN_EXE_hyperarc");
    for redirect in ["2>&-", "2>/dev/full"] {
        let status = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "exec {redirect}; exec \"$0\" mesh info no-such-mesh"
            ))
            .arg(bin)
            .status()
            .expect("runs");
        assert_eq!(status.code(), Some(1), "{redirect}");
    }
    let _ = std::io::stdout().flush();
}

/// Mounts a tmpfs of `options` at a new folder, or says loudly why not (it needs root, as
/// CI has) and returns `None`.
fn tmpfs(f: &Fixtures, name: &str, options: &str) -> Option<PathBuf> {
    let dir = f.0.join(name);
    std::fs::create_dir_all(&dir).expect("mount point");
    let ok = Command::new("mount")
        .args(["-t", "tmpfs", "-o", options, "tmpfs"])
        .arg(&dir)
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if ok {
        Some(dir)
    } else {
        eprintln!(
            "\n!!!!! SKIPPED the {name} write check: cannot mount a tmpfs here (needs root) !!!!!\n"
        );
        None
    }
}

#[test]
fn a_full_or_read_only_disk_is_reported_and_the_old_file_kept() {
    let f = Fixtures::new("disk");
    for (name, options, needle) in [
        ("full", "size=8k", "No space left"),
        ("readonly", "ro,size=64k", "Read-only file system"),
    ] {
        let Some(dir) = tmpfs(&f, name, options) else {
            continue;
        };
        let old = dir.join("old.4off");
        // The read-only one is written before it is remounted read-only.
        if name == "readonly" {
            let _ = Command::new("mount")
                .args(["-o", "remount,rw"])
                .arg(&dir)
                .status();
        }
        std::fs::write(&old, "the old file").expect("old file");
        if name == "readonly" {
            let _ = Command::new("mount")
                .args(["-o", "remount,ro"])
                .arg(&dir)
                .status();
        }
        let target = old.display().to_string();
        check(&case(
            name,
            &["mesh", "export", "120-cell", "-o", &target],
            End::Fails(needle),
        ));
        assert_eq!(
            std::fs::read_to_string(&old).expect("old"),
            "the old file",
            "{name}"
        );
        let left: Vec<_> = std::fs::read_dir(&dir)
            .expect("list")
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(left.len(), 1, "{name}: nothing but the old file: {left:?}");
        let _ = Command::new("umount").arg(&dir).status();
    }
}
