//! The device-neutral controller (pure) and the space mouse through a stand-in spacenavd
//! speaking the original protocol on a Unix socket.

use glam::DVec4;
use hyperarc::control::{DeviceMode, DeviceSettings, device_step, plane_rates};
use hyperarc::math::{Plane, Rot4};

fn only(i: usize) -> [f32; 6] {
    std::array::from_fn(|k| if k == i { 1.0 } else { 0.0 })
}

/// Each axis alone turns only its own plane, with the signs the wire gives.
#[test]
fn each_axis_alone_turns_only_its_plane() {
    let s = DeviceSettings::default();
    // tx, ty, tz → xw, yw, zw; rx, ry, rz → yz, zx (xz reversed), xy.
    let want = [
        (Plane::Xw, 1.0),
        (Plane::Yw, 1.0),
        (Plane::Zw, 1.0),
        (Plane::Yz, 1.0),
        (Plane::Xz, -1.0),
        (Plane::Xy, 1.0),
    ];
    for (axis, (plane, sign)) in want.into_iter().enumerate() {
        let rates = plane_rates(only(axis), &s);
        let k = Plane::ALL.iter().position(|p| *p == plane).expect("plane");
        for (j, r) in rates.iter().enumerate() {
            if j == k {
                assert!(
                    (r - sign * 90f64.to_radians()).abs() < 1e-9,
                    "axis {axis}: {rates:?}"
                );
            } else {
                assert_eq!(*r, 0.0, "axis {axis} moves plane {j}");
            }
        }
        let step = device_step(rates, 0.1);
        let reference = Rot4::from_plane_angle(plane, sign * 9f64.to_radians()).expect("ok");
        assert!(step.approx_eq(&reference, 1e-12), "axis {axis}");
    }
    // +tx turns x toward w.
    let turned = device_step(plane_rates(only(0), &s), 0.1).rotate(DVec4::X);
    assert!(turned.w > 0.1, "{turned}");
}

/// Equal rz and tz drive xy and zw equally: an isoclinic rotation.
#[test]
fn equal_rz_and_tz_give_an_isoclinic_rotation() {
    let s = DeviceSettings::default();
    let step = device_step(plane_rates([0.0, 0.0, 0.7, 0.0, 0.0, 0.7], &s), 0.2);
    let [a, b] = step.decompose().angles;
    assert!(a > 0.01 && (a - b).abs() < 1e-9, "{a} {b}");
}

/// Inside the dead zone nothing moves; the 3-DOF mode ignores the rotations; the
/// dominant mode moves only the strongest axis.
#[test]
fn dead_zone_and_modes() {
    let s = DeviceSettings::default();
    assert_eq!(
        plane_rates([0.05, -0.05, 0.07, 0.0, 0.06, -0.07], &s),
        [0.0; 6]
    );
    assert_eq!(device_step([0.0; 6], 0.1), Rot4::IDENTITY);
    let three = DeviceSettings {
        mode: DeviceMode::ThreeDof,
        ..s
    };
    let r = plane_rates([0.5, 0.0, 0.0, 1.0, 1.0, 1.0], &three);
    assert!(r[2] > 0.0 && r[0] == 0.0 && r[1] == 0.0 && r[3] == 0.0);
    let dominant = DeviceSettings {
        mode: DeviceMode::Dominant,
        ..s
    };
    let r = plane_rates([0.5, 0.9, 0.0, 0.3, 0.0, 0.0], &dominant);
    assert_eq!(r.iter().filter(|x| **x != 0.0).count(), 1);
    assert!(r[4] > 0.0, "ty → yw is the strongest");
    let inverted = DeviceSettings {
        invert: [true, false, false, false, false, false],
        ..s
    };
    assert!(plane_rates(only(0), &inverted)[2] < 0.0);
}

/// A million steps of a wandering device stay a rotation: unit factors.
#[test]
fn a_million_steps_stay_unit() {
    let s = DeviceSettings::default();
    let mut r = Rot4::IDENTITY;
    for i in 0..1_000_000u32 {
        let t = f64::from(i) * 1e-3;
        let axes = [
            t.sin(),
            (1.3 * t).cos(),
            (0.7 * t).sin(),
            (0.3 * t).cos(),
            t.cos(),
            (2.1 * t).sin(),
        ]
        .map(|v| v as f32);
        r = device_step(plane_rates(axes, &s), 1.0 / 120.0) * r;
    }
    assert!((r.p().length() - 1.0).abs() < 1e-12 && (r.q().length() - 1.0).abs() < 1e-12);
}

fn event(words: [i32; 8]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// `hyperarc devices --watch` against a stand-in spacenavd: it reads motion and buttons,
/// skips a garbage event, survives the daemon going away and coming back, and ends with
/// the orientation the motion turned: 50 full pushes of tx, 10 ms each at 90°/s, is 45°
/// in xw.
#[test]
fn devices_watch_reads_a_stand_in_spacenavd() {
    use std::io::Write;
    let dir = std::env::temp_dir().join(format!("hyperarc-spnav-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let sock = dir.join("spnav.sock");
    let _ = std::fs::remove_file(&sock);
    let listener = std::os::unix::net::UnixListener::bind(&sock).expect("bind");
    let server = std::thread::spawn(move || {
        for round in 0..2 {
            let (mut s, _) = listener.accept().expect("accept");
            for _ in 0..25 {
                s.write_all(&event([0, 350, 0, 0, 0, 0, 0, 10]))
                    .expect("motion");
                std::thread::sleep(std::time::Duration::from_millis(2));
            }
            if round == 0 {
                s.write_all(&event([1, 3, 0, 0, 0, 0, 0, 0]))
                    .expect("press");
                s.write_all(&event([2, 3, 0, 0, 0, 0, 0, 0]))
                    .expect("release");
                // Garbage: an event kind the protocol does not have.
                s.write_all(&[0xAB; 32]).expect("garbage");
            }
            std::thread::sleep(std::time::Duration::from_millis(100));
            // Dropping the stream is the daemon going away.
        }
    });
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["devices", "--watch", "2.5", "--json"])
        .env("SPNAV_SOCKET", &sock)
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    server.join().expect("server");
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON line"))
        .collect();
    let motions = lines
        .iter()
        .filter(|l| l["event"]["Motion"].is_object())
        .count();
    let buttons = lines
        .iter()
        .filter(|l| l["event"]["Button"].is_object())
        .count();
    assert_eq!((motions, buttons), (50, 2), "{text}");
    let o = &lines.last().expect("a last line")["orientation"];
    let quat = |q: &serde_json::Value| ["w", "x", "y", "z"].map(|k| q[k].as_f64().expect("number"));
    let got = Rot4::from_wxyz(quat(&o["p"]), quat(&o["q"])).expect("rotation");
    let want = Rot4::from_plane_angle(Plane::Xw, 45f64.to_radians()).expect("ok");
    assert!(got.approx_eq(&want, 1e-5), "{got:?}");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        stderr.matches("connected to spacenavd").count(),
        2,
        "reconnected: {stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// With no daemon, `devices` says so quietly and `--watch` ends at the identity.
#[test]
fn no_daemon_is_quiet() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["devices", "--watch", "0.3", "--json"])
        .env("SPNAV_SOCKET", "/nonexistent/spnav.sock")
        .output()
        .expect("run");
    assert!(out.status.success());
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.lines().count(), 1, "{text}");
    assert!(text.contains("\"orientation\""));
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["devices", "--watch", "0"])
        .output()
        .expect("run");
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("0.1 to 3600"));
}

/// The gamepad's default mapping, through its pure state: each stick axis, trigger and
/// shoulder alone pushes only its device axis, with the issue's planes (left stick xw
/// and yw, right stick the 3D turn, triggers ±zw, shoulders ±xy); A, B and Start act
/// once a press; values out of range or not finite are tamed.
#[test]
fn the_gamepad_default_mapping_pushes_the_documented_axes() {
    use hyperarc::control::{PadAction, PadAxis, PadButton, PadEvent, PadMapping, PadState, Pads};
    let m = PadMapping::default();
    // Device axes: 0 tx (xw), 1 ty (yw), 2 tz (zw), 3 rx (yz), 4 ry (zx), 5 rz (xy).
    for (event, axis, sign) in [
        (PadEvent::Axis(PadAxis::LeftStickX, 1.0), 0, 1.0),
        (PadEvent::Axis(PadAxis::LeftStickY, 1.0), 1, 1.0),
        (PadEvent::Axis(PadAxis::RightStickX, 1.0), 4, 1.0),
        (PadEvent::Axis(PadAxis::RightStickY, 1.0), 3, -1.0),
        (PadEvent::Axis(PadAxis::RightTrigger, 1.0), 2, 1.0),
        (PadEvent::Axis(PadAxis::LeftTrigger, 1.0), 2, -1.0),
        (PadEvent::Button(PadButton::RightShoulder, true), 5, 1.0),
        (PadEvent::Button(PadButton::LeftShoulder, true), 5, -1.0),
    ] {
        let mut s = PadState::default();
        assert_eq!(s.apply(event, &m), None);
        let want: [f32; 6] = std::array::from_fn(|k| if k == axis { sign } else { 0.0 });
        assert_eq!(s.axes6(&m), want, "{event:?}");
    }
    // Both triggers cancel; a stick out of range is clamped, NaN is rest.
    let mut s = PadState::default();
    s.apply(PadEvent::Axis(PadAxis::LeftTrigger, 1.0), &m);
    s.apply(PadEvent::Axis(PadAxis::RightTrigger, 1.0), &m);
    s.apply(PadEvent::Axis(PadAxis::LeftStickX, 7.0), &m);
    s.apply(PadEvent::Axis(PadAxis::LeftStickY, f32::NAN), &m);
    assert_eq!(s.axes6(&m), [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    // Actions fire on the press only, once.
    let mut s = PadState::default();
    let press = |s: &mut PadState, b, down| s.apply(PadEvent::Button(b, down), &m);
    assert_eq!(
        press(&mut s, PadButton::South, true),
        Some(PadAction::AddKey)
    );
    assert_eq!(
        press(&mut s, PadButton::South, true),
        None,
        "held, no repeat"
    );
    assert_eq!(press(&mut s, PadButton::South, false), None);
    assert_eq!(press(&mut s, PadButton::East, true), Some(PadAction::Undo));
    assert_eq!(press(&mut s, PadButton::Start, true), Some(PadAction::Play));
    assert_eq!(press(&mut s, PadButton::North, true), None, "unbound");
    // Two pads add up; an unplugged one lets go; a flood of pad ids is capped.
    let mut pads = Pads::default();
    pads.apply(1, PadEvent::Axis(PadAxis::LeftStickX, 0.5), &m);
    pads.apply(2, PadEvent::Axis(PadAxis::LeftStickX, 0.25), &m);
    assert_eq!(pads.axes6(&m)[0], 0.75);
    pads.apply(1, PadEvent::Disconnected, &m);
    assert_eq!(pads.axes6(&m)[0], 0.25);
    for id in 100..10_000 {
        pads.apply(id, PadEvent::Axis(PadAxis::LeftStickY, 1.0), &m);
    }
    assert_eq!(pads.axes6(&m)[1], 1.0, "clamped");
    assert_eq!(pads.count(), 16, "the list stays small");
    // The mapping round-trips through the settings' JSON.
    let s = DeviceSettings::default();
    let back: DeviceSettings =
        serde_json::from_str(&serde_json::to_string(&s).expect("json")).expect("back");
    assert_eq!(back, s);
    // Old settings without a pad mapping get the default one.
    let old: DeviceSettings = serde_json::from_str(r#"{"dead_zone":0.2}"#).expect("old");
    assert_eq!(old.pad, PadMapping::default());
}
