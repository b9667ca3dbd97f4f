//! The one name uniquifier of the workspace.
//!
//! A name is given as asked when it is free; otherwise it gets `{separator}k` appended for the
//! smallest `k ≥ 2` that makes it free. Every name handed out is remembered, so a suffixed name
//! can never clash with a later one either. Callers pick the separator their names use
//! elsewhere, so that a suffix reads as such: lowered row names `#` (as in `source#role`), the
//! LP writer `_` (its sanitiser's replacement character), the HiGHS LP-file names `~`.

use indexmap::IndexSet;

/// Hands out unique names (see the module docs).
#[derive(Clone, Debug)]
pub struct UniqueNames {
    separator: String,
    given: IndexSet<String>,
}

impl UniqueNames {
    /// An empty set of names that suffixes clashes with `separator` and a number.
    pub fn new(separator: &str) -> Self {
        UniqueNames {
            separator: separator.to_string(),
            given: IndexSet::new(),
        }
    }

    /// `base` if it is still free, else `base{separator}k` for the smallest free `k ≥ 2`;
    /// the name returned is taken from now on.
    pub fn claim(&mut self, base: &str) -> String {
        let mut name = base.to_string();
        let mut k = 1;
        while self.given.contains(&name) {
            k += 1;
            name = format!("{base}{}{k}", self.separator);
        }
        self.given.insert(name.clone());
        name
    }

    /// Every name of `names`, in order, made unique (a fresh uniquifier with `separator`).
    pub fn all<S: AsRef<str>>(separator: &str, names: impl IntoIterator<Item = S>) -> Vec<String> {
        let mut u = UniqueNames::new(separator);
        names.into_iter().map(|n| u.claim(n.as_ref())).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clashes_get_the_smallest_free_suffix() {
        let got = UniqueNames::all("#", ["a", "a", "a#2", "a", "b"]);
        assert_eq!(got, ["a", "a#2", "a#2#2", "a#3", "b"]);
        assert_eq!(UniqueNames::all("_", ["x", "x"]), ["x", "x_2"]);
    }
}
