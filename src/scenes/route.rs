//! "Start here": the lecture as a route for a student who missed it. One stop per scene, in
//! lecture order: a paragraph that needs no slides and a task for each of the scene's steps
//! (one task where the scene has no steps). Each scene says its own stop (`SceneInfo::route`,
//! beside its lesson), so the route is the registry's order and needs no list of its own.

use super::REGISTRY;

/// One stop of the route.
pub struct Stop {
    /// What the scene is about, in plain words (two or three sentences).
    pub intro: &'static str,
    /// A task per step of the scene (`Scene::steps`), or one for a scene without steps.
    pub tasks: &'static [&'static str],
}

/// The route, in lecture order: each scene's stop.
pub fn stops() -> impl Iterator<Item = &'static Stop> {
    REGISTRY.iter().map(|e| &e.info.route)
}

/// The stop of scene `name`.
pub fn stop(name: &str) -> Option<&'static Stop> {
    REGISTRY.iter().map(|e| e.info).find(|i| i.name == name).map(|i| &i.route)
}

/// How many stops the route has, in a word for its first sentence ("Eleven scenes, …"): counted
/// from the registry, so the sentence stays true when a scene is added.
pub fn count_in_words() -> String {
    number_word(REGISTRY.len())
}

/// `n` as a capitalised English word up to twenty, in digits beyond.
fn number_word(n: usize) -> String {
    const WORDS: [&str; 21] = [
        "Zero",
        "One",
        "Two",
        "Three",
        "Four",
        "Five",
        "Six",
        "Seven",
        "Eight",
        "Nine",
        "Ten",
        "Eleven",
        "Twelve",
        "Thirteen",
        "Fourteen",
        "Fifteen",
        "Sixteen",
        "Seventeen",
        "Eighteen",
        "Nineteen",
        "Twenty",
    ];
    WORDS.get(n).map_or_else(|| n.to_string(), |w| (*w).to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stop_has_a_task_per_step() {
        assert_eq!(stops().count(), REGISTRY.len());
        for e in REGISTRY {
            let (here, name) = (&e.info.route, e.info.name);
            let steps = (e.make)().steps().len();
            assert_eq!(here.tasks.len(), steps.max(1), "{name}: {} tasks for {steps} steps", here.tasks.len());
            assert!(here.intro.len() > 80 && here.tasks.iter().all(|t| t.ends_with(['?', '.'])), "{name}");
            assert!(stop(name).is_some_and(|s| std::ptr::eq(s, here)), "{name}");
        }
        assert!(stop("nope").is_none());
    }

    #[test]
    fn the_count_reads_as_a_word() {
        assert_eq!(count_in_words(), "Eleven");
        assert_eq!([number_word(1), number_word(12), number_word(21)], ["One", "Twelve", "21"]);
    }
}
