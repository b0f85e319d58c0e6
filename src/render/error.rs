//! What can go wrong when rendering, reading back and saving images: one typed error for the
//! renderer, the offscreen pass, headless rendering, Export PNG and `rotlab render`.

use std::fmt;

/// Output sides (physical pixels) that offscreen renders accept: the same range the CLI's
/// `--size` parses, so a size the CLI takes never fails later as a render error.
pub const OUTPUT_SIDE: std::ops::RangeInclusive<u32> = 16..=8192;

#[derive(Debug)]
pub enum RenderError {
    /// No GPU adapter, software renderers included (or no GPU given to the app).
    NoAdapter(String),
    /// The adapter would not open a device, or the device was lost or failed a wait.
    DeviceLost(String),
    /// An output size outside [`OUTPUT_SIDE`] or above the device's texture limit.
    BadSize { width: u32, height: u32, max: u32 },
    /// Copying or mapping pixels back to the CPU failed.
    Readback(String),
    /// Encoding or decoding a PNG failed.
    Png(String),
    /// Reading or writing a file (or saving a download) failed; `what` says what was tried
    /// (`write lock.png`).
    Io { what: String, source: std::io::Error },
}

impl RenderError {
    /// The size error when `width`×`height` is outside [`OUTPUT_SIDE`] or above `device_max`.
    pub fn check_size(width: u32, height: u32, device_max: u32) -> Result<(), Self> {
        let max = (*OUTPUT_SIDE.end()).min(device_max);
        let ok = |s: u32| OUTPUT_SIDE.contains(&s) && s <= max;
        if ok(width) && ok(height) { Ok(()) } else { Err(Self::BadSize { width, height, max }) }
    }

    /// An I/O error while doing `what` (`read golden.png`).
    pub fn io(what: impl fmt::Display, source: std::io::Error) -> Self {
        Self::Io { what: what.to_string(), source }
    }

    /// True for errors in what the caller asked for (a size), not in the machine.
    pub fn is_usage(&self) -> bool {
        matches!(self, Self::BadSize { .. })
    }
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoAdapter(e) => write!(
                f,
                "no GPU adapter found ({e}). On Debian install a software renderer: \
                 apt-get install mesa-vulkan-drivers libvulkan1"
            ),
            Self::DeviceLost(e) => write!(f, "the GPU device failed: {e}"),
            Self::BadSize { width, height, max } => {
                write!(f, "size {width}x{height} is out of range ({}..={max} pixels per side)", OUTPUT_SIDE.start())
            }
            Self::Readback(e) => write!(f, "GPU read-back failed: {e}"),
            Self::Png(e) => write!(f, "PNG: {e}"),
            Self::Io { what, source } => write!(f, "cannot {what}: {source}"),
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
