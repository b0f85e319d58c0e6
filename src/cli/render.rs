//! `rotlab render STATE --out FILE.png [--size WxH]`: a URL-hash state rendered offscreen, as
//! the page shows it in embed mode ([`crate::headless`]).

use std::path::PathBuf;

use super::{CliError, Io};

pub(super) const HELP: &str = "\
STATE uses the URL-hash grammar (scene=NAME&key=value&…), as in index.html#STATE.

Examples:
  rotlab render 'scene=slerp&from=wxyz:1,0,0,0&to=axis-angle:0,0,1,90&t=0.5' --out slerp.png
  rotlab render 'scene=gimbal&rot=euler:xyz:10,90,20&embed=1' --out gimbal.png --size 800x600";

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// URL-hash state, e.g. `scene=slerp&t=0.5`.
    #[arg(value_name = "STATE", allow_hyphen_values = true)]
    state: String,
    /// Output PNG file.
    #[arg(long, value_name = "FILE.png")]
    out: PathBuf,
    /// Image size in physical pixels.
    #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = parse_size)]
    size: (u32, u32),
}

pub(super) fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("expected WxH (e.g. 1280x720), got {s:?}"))?;
    // Exactly the sides rendering accepts, so a bad size is a usage error (exit 2) here.
    let range = crate::render::error::OUTPUT_SIDE;
    let p = |v: &str| -> Result<u32, String> {
        match v.trim().parse::<u32>() {
            Ok(n) if range.contains(&n) => Ok(n),
            _ => Err(format!("size {v:?} must be a whole number of pixels in {}..={}", range.start(), range.end())),
        }
    };
    Ok((p(w)?, p(h)?))
}

/// Renders; a failure is reported here under `rotlab render:` (exit 2 for a bad state or
/// size, 1 when rendering itself failed).
pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let (w, h) = a.size;
    match crate::headless::render_state_to_png(&a.state, &a.out, w, h) {
        Ok(()) => {
            // As before the split: a failed write of this line does not fail the render.
            let _ = writeln!(io.out, "wrote {} ({w}x{h})", a.out.display());
            Ok(())
        }
        Err(e) => {
            let _ = writeln!(io.err, "rotlab render: error: {e}");
            Err(CliError::Failed(if e.is_usage() { 2 } else { 1 }))
        }
    }
}
