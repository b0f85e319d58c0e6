//! How the page is set up, whatever the scene: the app's URL keys `embed`, `controls` and
//! `backend`, read and written in one place (their names and meanings are
//! [`crate::spec::hash::APP_KEYS`]; `cam` and `zoom` are the view cameras'
//! ([`crate::ui::viewport::ViewCameras::from_keys`]), `ex`, `seed`, `lock` and `graded` the
//! exercises'; `scene` the registry's).

use crate::spec::hash::HashState;

/// What an embed shows under its view (`controls=none|min|full`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) enum Controls {
    /// The view alone.
    None,
    /// The scene's essential controls and readout (the default).
    #[default]
    Min,
    /// The scene's whole panel.
    Full,
}

impl Controls {
    const NAMES: [&'static str; 3] = ["none", "min", "full"];

    fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    fn from_name(s: &str) -> Self {
        match s {
            "none" => Self::None,
            "full" => Self::Full,
            _ => Self::Min,
        }
    }
}

/// The backends a link may force.
const BACKENDS: [&str; 2] = ["webgpu", "webgl2"];

/// The page's set-up from its URL keys.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct PageKeys {
    /// `embed=1`: chrome-less, for iframes.
    pub embed: bool,
    /// What an embed shows of the controls.
    pub controls: Controls,
    /// `backend=webgpu|webgl2` from the link: the loader's choice, kept in the state so a
    /// reload or a shared link forces the same backend.
    pub backend: Option<&'static str>,
}

impl PageKeys {
    /// Reads the keys; a bad value is said in `notes` and falls back to the default.
    pub(super) fn read(state: &HashState, notes: &mut Vec<String>) -> Self {
        let embed = match state.get_bool("embed") {
            Some(Ok(b)) => b,
            Some(Err(e)) => {
                notes.push(e.to_string());
                false
            }
            None => false,
        };
        let backend = match state.get_choice("backend", &BACKENDS) {
            Some(Ok(b)) => Some(b),
            Some(Err(e)) => {
                notes.push(format!("{e} (the page chose the backend itself)"));
                None
            }
            None => None,
        };
        let controls = match state.get_choice("controls", &Controls::NAMES) {
            Some(Ok(c)) => Controls::from_name(c),
            Some(Err(e)) => {
                notes.push(e.to_string());
                Controls::Min
            }
            None => Controls::Min,
        };
        Self { embed, controls, backend }
    }

    /// Writes the keys that differ from the defaults.
    pub(super) fn write(&self, state: &mut HashState) {
        if self.embed {
            state.set("embed", "1");
        }
        if self.controls != Controls::Min {
            state.set("controls", self.controls.name());
        }
        if let Some(b) = self.backend {
            state.set("backend", b);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::hash::APP_KEYS;

    #[test]
    fn the_page_keys_round_trip_and_are_in_the_one_table() {
        for text in ["", "embed=1", "embed=1&controls=full&backend=webgl2", "controls=none"] {
            let mut notes = Vec::new();
            let keys = PageKeys::read(&HashState::parse(text), &mut notes);
            assert!(notes.is_empty(), "{text}: {notes:?}");
            let mut out = HashState::new();
            keys.write(&mut out);
            assert_eq!(out.to_hash_string(), text);
            for (k, _) in out.iter() {
                assert!(APP_KEYS.iter().any(|a| a.name == k), "{k} is not in APP_KEYS");
            }
        }
        let mut notes = Vec::new();
        let keys = PageKeys::read(&HashState::parse("embed=maybe&controls=most&backend=glide"), &mut notes);
        assert_eq!(keys, PageKeys::default());
        assert_eq!(notes.len(), 3, "{notes:?}");
    }
}
