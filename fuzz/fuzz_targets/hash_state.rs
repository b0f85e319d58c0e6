//! Fuzzes the URL-hash state: `HashState::parse`, then every typed getter on every key, then
//! `to_hash_string` → `parse` must keep the pairs; `scene` resolves through the registry
//! (`scenes::from_state`); and the app must accept the state:
//! `RotlabApp::with_host(..).state_string()` never panics and starts with `scene=`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::scenes::{REGISTRY, from_state};
use rotlab::spec::{HashState, MAX_HASH_LEN, ParsedRotation};
use rotlab::ui::viewport::Orbit;

fn unit(r: &ParsedRotation) {
    let q = r.quat;
    let n = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
    assert!(q.is_finite() && (n - 1.0).abs() < 1e-9, "accepted a non-unit or non-finite rotation {q:?}");
}

fuzz_target!(init: rotlab::check_fuzzing_build(), |data: &[u8]| {
    let s = String::from_utf8_lossy(data);
    let st = HashState::parse(&s);

    // The spec layer reads `scene` as a name; the registry says which scene it is (or the
    // default, with a note, for one it does not have).
    let name = st.scene_name();
    if let Some(Ok(n)) = &name {
        assert!(!n.is_empty() && n.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-'));
    }
    let (scene, issue) = from_state(&st);
    assert!(scene < REGISTRY.len());
    match (&name, &issue) {
        (None, None) => assert_eq!(REGISTRY[scene].info.name, rotlab::spec::DEFAULT_SCENE),
        (Some(Ok(n)), None) => assert_eq!(REGISTRY[scene].info.name, *n),
        (Some(Err(e)), None) => panic!("a bad scene name opened a scene without a note: {e}"),
        (Some(_), Some(e)) => assert!(e.key == "scene" && e.to_string().contains("unknown scene")),
        (None, Some(e)) => panic!("a note for a missing scene: {e}"),
    }
    let keys: Vec<String> = st.keys().map(str::to_owned).collect();
    for k in &keys {
        assert!(!k.is_empty(), "empty key kept");
        let _ = st.get(k);
        if let Some(Ok(r)) = st.get_rotation(k) {
            unit(&r);
        }
        if let Some(Ok(list)) = st.get_rotations(k) {
            list.iter().for_each(unit);
        }
        for range in [0.0..=1.0, -1e300..=1e300, f64::MIN..=f64::MAX] {
            if let Some(Ok(x)) = st.get_f64_in(k, range.clone()) {
                assert!(x.is_finite() && range.contains(&x), "{k}: accepted {x}");
            }
        }
        if let Some(Ok(n)) = st.get_usize_in(k, 1..=1000) {
            assert!((1..=1000).contains(&n));
        }
        let _ = st.get_usize_in(k, 0..=usize::MAX);
        let _ = st.get_bool(k);
        if let Some(Ok(c)) = st.get_choice(k, &["stereo", "ortho"]) {
            assert!(c == "stereo" || c == "ortho");
        }
        let _ = st.get_choice(k, &[]);
        let _ = st.get_euler_seq(k);
        let _ = st.get_method(k);
        // Errors format (they shorten the value with an excerpt).
        if let Some(Err(e)) = st.get_bool(k) {
            let _ = e.to_string();
        }
    }
    let _ = st.unknown_keys(&["part", "demo"]);

    // Round trip: writing and re-reading keeps every pair, in order (when it fits the limit).
    let written = st.to_hash_string();
    if written.len() <= MAX_HASH_LEN {
        let again = HashState::parse(&written);
        let a: Vec<(&str, &str)> = st.iter().collect();
        let b: Vec<(&str, &str)> = again.iter().collect();
        assert_eq!(a, b, "round trip of {written:?}");
        assert!(again.issues.is_empty(), "{:?} from {written:?}", again.issues);
        assert_eq!(again.to_hash_string(), written);
    }
    let _ = HashState::parse(&st.to_url_hash());

    // The app applies any state without panicking and writes a deep link back.
    let ctx = egui::Context::default();
    let app = RotlabApp::with_host(&ctx, Box::new(StaticHost(s.into_owned())), Some("fuzz".into()), Orbit::Fixed);
    let out = app.state_string();
    assert!(out.starts_with("scene="), "state_string {out:?}");
    // What the app writes is itself a state it accepts and keeps.
    let again = RotlabApp::with_host(&ctx, Box::new(StaticHost(out.clone())), Some("fuzz".into()), Orbit::Fixed);
    assert!(again.state_string().starts_with("scene="));
});
