//! URL-hash state: parsing, percent-encoding, typed accessors, unknown keys, fuzzing.

use glam::DQuat;
use proptest::prelude::*;
use rotlab::math::*;
use rotlab::spec::*;

#[test]
fn parse_and_typed_accessors() {
    let h = HashState::parse(
        "#scene=slerp&from=wxyz:1,0,0,0&to=euler:zxy:90,45,45&t=0.25&embed=1&play=0&proj=stereo&method=squad&seq=ZXZ",
    );
    assert!(h.issues.is_empty(), "{:?}", h.issues);
    assert_eq!(h.scene_name(), Some(Ok("slerp")));
    assert_eq!(h.get_rotation("from").unwrap().unwrap().quat, DQuat::IDENTITY);
    let to = h.get_rotation("to").unwrap().unwrap();
    assert_eq!(to.euler().unwrap().0.name(), "zxy");
    assert_eq!(h.get_f64_in("t", 0.0..=1.0), Some(Ok(0.25)));
    assert_eq!(h.get_bool("embed"), Some(Ok(true)));
    assert_eq!(h.get_bool("play"), Some(Ok(false)));
    assert_eq!(h.get_choice("proj", &["stereo", "ortho"]), Some(Ok("stereo")));
    assert_eq!(h.get_method("method"), Some(Ok(InterpMethod::Squad)));
    assert_eq!(h.get_euler_seq("seq"), Some(Ok(EulerSeq::from_name("ZXZ").unwrap())));
    assert!(h.get("cam").is_none() && h.get_rotation("cam").is_none());
    assert_eq!(h.keys().collect::<Vec<_>>(), ["scene", "from", "to", "t", "embed", "play", "proj", "method", "seq"]);
    assert!(h.unknown_keys(&[]).is_empty());
}

#[test]
fn bad_values_are_errors_naming_key_and_value() {
    let h = HashState::parse("scene=nope&t=2&embed=yes&proj=fisheye&method=cubic&seq=xxy&rot=euler:xyz:1,2&n=abc");
    // The spec layer reads the name; the registry (above it) says whether a scene has it.
    assert_eq!(h.scene_name(), Some(Ok("nope")));
    let (scene, e) = rotlab::scenes::from_state(&h);
    assert_eq!(rotlab::scenes::REGISTRY[scene].info.name, DEFAULT_SCENE);
    let e = e.unwrap().to_string();
    assert!(e.contains("scene=\"nope\"") && e.contains("unknown scene"), "{e}");
    let e = h.get_f64_in("t", 0.0..=1.0).unwrap().unwrap_err();
    assert!(e.to_string().contains("outside 0..=1"), "{e}");
    assert!(h.get_bool("embed").unwrap().is_err());
    assert!(h.get_choice("proj", &["stereo", "ortho"]).unwrap().is_err());
    assert!(h.get_method("method").unwrap().is_err());
    assert!(h.get_euler_seq("seq").unwrap().is_err());
    let e = h.get_rotation("rot").unwrap().unwrap_err();
    assert!(e.to_string().contains("expected 3"), "{e}");
    assert!(h.get_usize_in("n", 0..=10).unwrap().is_err());
    assert_eq!(h.unknown_keys(&[]), vec!["n".to_owned()]);
    assert!(h.unknown_keys(&["n"]).is_empty());
}

#[test]
fn scene_is_read_as_a_name_and_checked_against_the_registry() {
    assert_eq!(HashState::parse("scene=matrix-drift").scene_name(), Some(Ok("matrix-drift")));
    assert_eq!(HashState::parse("t=1").scene_name(), None);
    for bad in ["scene=", "scene=SLERP", "scene=slerp%20", "scene=-x", "scene=a_b"] {
        let e = HashState::parse(bad).scene_name().unwrap().unwrap_err();
        assert!(e.to_string().contains("not a scene name"), "{bad}: {e}");
        // Whatever its form, a name no scene has opens the default with the same note.
        let (scene, e) = rotlab::scenes::from_state(&HashState::parse(bad));
        assert_eq!(rotlab::scenes::REGISTRY[scene].info.name, DEFAULT_SCENE, "{bad}");
        assert!(e.unwrap().message.starts_with("unknown scene (expected one of representations, "), "{bad}");
    }
    for (i, name) in rotlab::scenes::names().enumerate() {
        let h = HashState::parse(&format!("scene={name}"));
        assert_eq!(h.scene_name(), Some(Ok(name)), "every registry name has the form");
        assert_eq!(rotlab::scenes::from_state(&h), (i, None));
    }
    let (scene, e) = rotlab::scenes::from_state(&HashState::parse("t=0.5"));
    assert_eq!((rotlab::scenes::REGISTRY[scene].info.name, e), (DEFAULT_SCENE, None));
}

#[test]
fn keys_joined_by_semicolons() {
    let h = HashState::parse("scene=squad&keys=wxyz:1,0,0,0;euler:xyz:90,0,0;axis-angle:0,1,0,45");
    let k = h.get_rotations("keys").unwrap().unwrap();
    assert_eq!(k.len(), 3);
    let h = HashState::parse("keys=wxyz:1,0,0,0;bogus:1");
    let e = h.get_rotations("keys").unwrap().unwrap_err();
    assert!(e.to_string().starts_with("key 2 form \"bogus\""), "{e}");
}

#[test]
fn percent_encoding_round_trip_and_plus_is_literal() {
    let h = HashState::parse("a=1+2&b=x%20y&c=%26%3D%25%23&d=%E2%9C%93&e=50%&f=%zz");
    assert_eq!(h.get("a"), Some("1+2"));
    assert_eq!(h.get("b"), Some("x y"));
    assert_eq!(h.get("c"), Some("&=%#"));
    assert_eq!(h.get("d"), Some("✓"));
    assert_eq!(h.get("e"), Some("50%"));
    assert_eq!(h.get("f"), Some("%zz"));
    assert_eq!(h.issues.len(), 2, "{:?}", h.issues);
    let mut h = HashState::new();
    h.set("scene", "paths");
    h.set("keys", "euler:xyz:0,0,0;euler:xyz:90,0,0");
    h.set("note", "a&b=c d#%+");
    let s = h.to_hash_string();
    assert_eq!(s, "scene=paths&keys=euler:xyz:0,0,0;euler:xyz:90,0,0&note=a%26b%3Dc%20d%23%25%2B");
    assert_eq!(HashState::parse(&s), h);
    assert_eq!(HashState::parse(&h.to_url_hash()), h);
}

#[test]
fn ordering_duplicates_setters() {
    let mut h = HashState::parse("scene=euler&t=0.5&scene=gimbal&&=x&flag");
    assert_eq!(h.get("scene"), Some("gimbal"));
    assert_eq!(h.keys().collect::<Vec<_>>(), ["scene", "t", "flag"]);
    assert_eq!(h.get("flag"), Some(""));
    assert_eq!(h.issues.len(), 2, "{:?}", h.issues);
    h.set_f64("t", 0.123_456_789);
    h.set_bool("embed", true);
    h.set_quat("rot", -DQuat::IDENTITY);
    assert_eq!(h.to_hash_string(), "scene=gimbal&t=0.123457&flag=&embed=1&rot=wxyz:1,0,0,0");
    assert_eq!(h.remove("flag").as_deref(), Some(""));
    assert_eq!(h.len(), 4);
    assert!(!h.is_empty());
    assert!(HashState::parse("").is_empty());
    assert!(HashState::parse("#").is_empty());
}

#[test]
fn huge_hash_is_truncated_not_fatal() {
    let s = format!("scene=slerp&x={}", "é".repeat(70_000));
    let h = HashState::parse(&s);
    assert_eq!(h.get("scene"), Some("slerp"));
    assert!(h.issues.iter().any(|i| i.contains("longer than")));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn hash_parse_never_panics(s in ".{0,120}") {
        let h = HashState::parse(&s);
        let _ = h.scene_name();
        let (scene, _) = rotlab::scenes::from_state(&h);
        prop_assert!(scene < rotlab::scenes::REGISTRY.len());
        for k in ["rot", "from", "to", "keys", "t", "cam"] {
            let _ = h.get_rotation(k);
            let _ = h.get_rotations(k);
            let _ = h.get_f64_in(k, 0.0..=1.0);
            let _ = h.get_bool(k);
            let _ = h.get_usize_in(k, 0..=100);
        }
        // Writing and re-reading keeps every pair.
        let again = HashState::parse(&h.to_hash_string());
        prop_assert_eq!(again.iter().collect::<Vec<_>>(), h.iter().collect::<Vec<_>>());
    }

    #[test]
    fn set_then_parse_round_trips(pairs in prop::collection::vec(("[a-z]{1,6}", ".{0,20}"), 0..8)) {
        let mut h = HashState::new();
        for (k, v) in &pairs {
            h.set(k, v);
        }
        let again = HashState::parse(&h.to_hash_string());
        prop_assert!(again.issues.is_empty());
        prop_assert_eq!(again.iter().collect::<Vec<_>>(), h.iter().collect::<Vec<_>>());
    }
}
