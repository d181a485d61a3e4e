//! Gamepads through gilrs (evdev and udev on Linux), turned into the device layer's
//! [`PadEvent`]s on a thread that blocks on gilrs and wakes the window. With no input
//! subsystem (a container, a remote session) there are just no gamepads: nothing is
//! printed and nothing fails. Without the `gamepad` feature (`--no-default-features`,
//! which needs no libudev to build) there are none either, and the reason says so.

use std::sync::{Arc, Mutex, mpsc};
#[cfg(feature = "gamepad")]
use std::time::Duration;

#[cfg(feature = "gamepad")]
use gilrs::{Axis, Button, EventType, Gilrs};

#[cfg(feature = "gamepad")]
use crate::control::{PadAxis, PadButton};
use crate::control::{PadEvent, PadSource};

/// Called from the reading thread when events arrive (the window asks for a frame).
pub type Waker = Box<dyn Fn() + Send>;

/// The gamepads gilrs sees, read on a thread of their own so an idle window sleeps until
/// a pad moves; or why there are none.
pub struct GilrsPads {
    events: Option<mpsc::Receiver<(usize, PadEvent)>>,
    names: Arc<Mutex<Vec<String>>>,
    why_not: Option<String>,
}

impl std::fmt::Debug for GilrsPads {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GilrsPads")
            .field("available", &self.events.is_some())
            .field("why_not", &self.why_not)
            .finish()
    }
}

/// How long the thread waits for an event before it looks whether it is still wanted.
#[cfg(feature = "gamepad")]
const WAIT: Duration = Duration::from_millis(200);

#[cfg(feature = "gamepad")]
fn names_of(g: &Gilrs) -> Vec<String> {
    g.gamepads().map(|(_, p)| p.name().to_owned()).collect()
}

impl GilrsPads {
    /// A build without the `gamepad` feature: no pads, and the reason.
    #[cfg(not(feature = "gamepad"))]
    #[must_use]
    pub fn open(_wake: Option<Waker>) -> Self {
        Self {
            events: None,
            names: Arc::default(),
            why_not: Some(
                "gamepads: this build has no gamepad support (built without the `gamepad` \
                 feature)"
                    .to_owned(),
            ),
        }
    }

    /// Opens gilrs and starts its reading thread, which calls `wake` after each event; a
    /// failure is kept as the reason there are no pads.
    #[cfg(feature = "gamepad")]
    #[must_use]
    pub fn open(wake: Option<Waker>) -> Self {
        let mut gilrs = match Gilrs::new() {
            Ok(g) => g,
            Err(e) => {
                let why = match e {
                    gilrs::Error::NotImplemented(_) => {
                        "gamepads are not supported on this platform".to_owned()
                    }
                    e => format!("gamepads cannot be read: {e}"),
                };
                return Self {
                    events: None,
                    names: Arc::default(),
                    why_not: Some(why),
                };
            }
        };
        let names = Arc::new(Mutex::new(names_of(&gilrs)));
        let (tx, rx) = mpsc::channel();
        let shared = Arc::clone(&names);
        let spawned = std::thread::Builder::new()
            .name("gamepads".into())
            .spawn(move || {
                loop {
                    // The reader is gone once it holds no share of the names.
                    if Arc::strong_count(&shared) == 1 {
                        return;
                    }
                    let Some(e) = gilrs.next_event_blocking(Some(WAIT)) else {
                        continue;
                    };
                    if matches!(e.event, EventType::Connected | EventType::Disconnected)
                        && let Ok(mut n) = shared.lock()
                    {
                        *n = names_of(&gilrs);
                    }
                    if let Some(pe) = event(e.event) {
                        if tx.send((usize::from(e.id), pe)).is_err() {
                            return; // Nobody reads any more.
                        }
                        if let Some(w) = &wake {
                            w();
                        }
                    }
                }
            });
        match spawned {
            Ok(_) => Self {
                events: Some(rx),
                names,
                why_not: None,
            },
            Err(e) => Self {
                events: None,
                names: Arc::default(),
                why_not: Some(format!("gamepads cannot be read: no thread ({e})")),
            },
        }
    }
}

#[cfg(feature = "gamepad")]
fn axis(a: Axis) -> Option<PadAxis> {
    Some(match a {
        Axis::LeftStickX => PadAxis::LeftStickX,
        Axis::LeftStickY => PadAxis::LeftStickY,
        Axis::RightStickX => PadAxis::RightStickX,
        Axis::RightStickY => PadAxis::RightStickY,
        _ => return None,
    })
}

#[cfg(feature = "gamepad")]
fn button(b: Button) -> Option<PadButton> {
    Some(match b {
        Button::South => PadButton::South,
        Button::East => PadButton::East,
        Button::North => PadButton::North,
        Button::West => PadButton::West,
        Button::LeftTrigger => PadButton::LeftShoulder,
        Button::RightTrigger => PadButton::RightShoulder,
        Button::Start => PadButton::Start,
        Button::Select => PadButton::Select,
        Button::DPadUp => PadButton::DPadUp,
        Button::DPadDown => PadButton::DPadDown,
        Button::DPadLeft => PadButton::DPadLeft,
        Button::DPadRight => PadButton::DPadRight,
        _ => return None,
    })
}

#[cfg(feature = "gamepad")]
/// gilrs's event as ours: the analog triggers (LeftTrigger2, RightTrigger2) come as
/// button values 0..1.
fn event(e: EventType) -> Option<PadEvent> {
    match e {
        EventType::AxisChanged(a, v, _) => axis(a).map(|a| PadEvent::Axis(a, v)),
        EventType::ButtonChanged(Button::LeftTrigger2, v, _) => {
            Some(PadEvent::Axis(PadAxis::LeftTrigger, v))
        }
        EventType::ButtonChanged(Button::RightTrigger2, v, _) => {
            Some(PadEvent::Axis(PadAxis::RightTrigger, v))
        }
        EventType::ButtonPressed(b, _) => button(b).map(|b| PadEvent::Button(b, true)),
        EventType::ButtonReleased(b, _) => button(b).map(|b| PadEvent::Button(b, false)),
        EventType::Disconnected => Some(PadEvent::Disconnected),
        _ => None,
    }
}

/// At most this many events a poll: a flood cannot stall a frame.
const MAX_EVENTS: usize = 1024;

impl PadSource for GilrsPads {
    fn poll(&mut self) -> Vec<(usize, PadEvent)> {
        self.events
            .as_ref()
            .map(|rx| rx.try_iter().take(MAX_EVENTS).collect())
            .unwrap_or_default()
    }

    fn pads(&self) -> Vec<String> {
        self.names.lock().map(|n| n.clone()).unwrap_or_default()
    }

    fn unavailable(&self) -> Option<String> {
        self.why_not.clone()
    }
}
