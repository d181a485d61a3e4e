//! `hyperarc devices`: what input devices there are, and `--watch` to see their events as
//! they arrive (as `evtest` does) with the orientation they turn the identity to.

use std::time::{Duration, Instant};

use crate::control::{DeviceSettings, PadEvent, PadSource, Pads, device_step, plane_rates};
use crate::files::gamepad::GilrsPads;
use crate::files::spacenav::{self, Spacenav, SpnavEvent};
use crate::math::Rot4;

/// Arguments of `hyperarc devices`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  hyperarc devices\n  hyperarc devices --watch 10 --json")]
pub struct DevicesArgs {
    /// Print the events for this many seconds (0.1 to 3600), then the orientation they
    /// turn the identity to with the default mapping.
    #[arg(value_parser = super::number::f64_arg, long)]
    pub watch: Option<f64>,
    /// One JSON object a line: each event, then {"orientation": {"p": …, "q": …}}.
    #[arg(long)]
    pub json: bool,
}

#[derive(serde::Serialize)]
struct EventLine<'a> {
    device: &'a str,
    event: SpnavEvent,
}

#[derive(serde::Serialize)]
struct PadLine {
    device: &'static str,
    pad: usize,
    event: PadEvent,
}

/// The gamepads line: their names, none, or why they cannot be read.
fn pads_line(pads: &GilrsPads) -> String {
    match (pads.unavailable(), pads.pads()) {
        (Some(why), _) => why,
        (None, names) if names.is_empty() => "gamepads: none found".to_owned(),
        (None, names) => format!("gamepads: {}", names.join(", ")),
    }
}

#[derive(serde::Serialize)]
struct OrientationLine {
    orientation: crate::scene::Orientation,
}

/// Runs `hyperarc devices`.
pub fn run(args: &DevicesArgs) -> anyhow::Result<()> {
    let path = spacenav::socket_path();
    let mut mouse = Spacenav::new(path.clone());
    let mut pads = GilrsPads::open(None);
    let Some(seconds) = args.watch else {
        mouse.connect_within_deadline();
        let state = if mouse.connected() {
            "connected".to_owned()
        } else {
            mouse.absent().to_string()
        };
        super::output::line(&format!(
            "space mouse: spacenavd at {} ({state})",
            path.display()
        ))?;
        super::output::line(&pads_line(&pads))?;
        return Ok(());
    };
    if !(0.1..=3600.0).contains(&seconds) {
        anyhow::bail!(
            "--watch takes 0.1 to 3600 seconds, got {}",
            crate::scene::limits::shown_number(seconds)
        );
    }
    let settings = DeviceSettings::default();
    let mut rot = Rot4::IDENTITY;
    let start = Instant::now();
    let mut was_connected = false;
    let mut last_absent = spacenav::Absent::NotTried;
    let mut pad_state = Pads::default();
    let mut last = Instant::now();
    if !pads.pads().is_empty() {
        super::output::note(&pads_line(&pads));
    }
    while start.elapsed().as_secs_f64() < seconds {
        for (pad, event) in pads.poll() {
            pad_state.apply(pad, event, &settings.pad);
            let line = if args.json {
                serde_json::to_string(&PadLine {
                    device: "gamepad",
                    pad,
                    event,
                })?
            } else {
                format!("gamepad {pad}: {}", pad_text(event))
            };
            super::output::line(&line)?;
        }
        // Held sticks and triggers turn by the time they are held.
        let dt = last.elapsed().as_secs_f64().min(0.1);
        last = Instant::now();
        let axes = pad_state.axes6(&settings.pad);
        rot = device_step(plane_rates(axes, &settings), dt) * rot;
        for e in mouse.poll() {
            if let SpnavEvent::Motion { axes, period_ms } = e {
                // The daemon's period, kept sane: a stall does not turn by seconds.
                let dt = f64::from(period_ms.clamp(0, 100)) / 1000.0;
                rot = device_step(plane_rates(spacenav::axes_of(axes), &settings), dt) * rot;
            }
            let line = if args.json {
                serde_json::to_string(&EventLine {
                    device: "spacenavd",
                    event: e,
                })?
            } else {
                format!("spacenavd: {}", spnav_text(e))
            };
            super::output::line(&line)?;
        }
        if !mouse.connected() && *mouse.absent() != last_absent {
            last_absent = mouse.absent().clone();
            if !matches!(
                last_absent,
                spacenav::Absent::NoDaemon | spacenav::Absent::NotTried
            ) {
                super::output::note(&format!("spacenavd at {}: {last_absent}", path.display()));
            }
        }
        if mouse.connected() != was_connected {
            was_connected = mouse.connected();
            let what = if was_connected {
                "connected to"
            } else {
                "lost"
            };
            super::output::note(&format!("{what} spacenavd at {}", path.display()));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    if mouse.trying() && mouse.absent() == &spacenav::Absent::NotTried {
        // Shorter than the connect deadline: say what was seen.
        super::output::note(&format!(
            "spacenavd at {}: something listens there but did not accept in the {} s watched",
            path.display(),
            crate::scene::limits::shown_number(seconds)
        ));
    }
    let end = OrientationLine {
        orientation: rot.into(),
    };
    if args.json {
        super::output::line(&serde_json::to_string(&end)?)?;
    } else {
        super::output::line(&orientation_text(&end.orientation))?;
    }
    Ok(())
}

/// A space mouse event in words.
fn spnav_text(e: SpnavEvent) -> String {
    match e {
        SpnavEvent::Motion { axes, period_ms } => format!(
            "motion tx {} ty {} tz {} rx {} ry {} rz {} ({period_ms} ms since the last)",
            axes[0], axes[1], axes[2], axes[3], axes[4], axes[5]
        ),
        SpnavEvent::Button { button, pressed } => {
            format!(
                "button {button} {}",
                if pressed { "pressed" } else { "released" }
            )
        }
    }
}

/// A gamepad event in words.
fn pad_text(e: PadEvent) -> String {
    match e {
        PadEvent::Axis(axis, v) => format!("{axis:?} at {v:.3}"),
        PadEvent::Button(b, down) => format!("{b:?} {}", if down { "pressed" } else { "released" }),
        PadEvent::Disconnected => "unplugged".to_owned(),
    }
}

/// The orientation as the other commands print it: p and q real part first.
fn orientation_text(o: &crate::scene::Orientation) -> String {
    let q = |q: &crate::math::QuatWxyz| format!("({:.6}, {:.6}, {:.6}, {:.6})", q.w, q.x, q.y, q.z);
    format!(
        "orientation: p = {}, q = {} (w x y z, real part first)",
        q(&o.p),
        q(&o.q)
    )
}
