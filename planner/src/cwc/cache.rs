//! A cache of contact wrench cones per stance set (FORMULATION.md §0 step 4, §4.1: "cache the
//! result per stance set, since it repeats over the samples of an interval").

use std::hash::Hash;

use indexmap::map::Entry;
use indexmap::IndexMap;

use super::cone::WrenchCone;
use super::rays::Contact;
use crate::error::PlannerError;

/// A key that identifies a stance exactly: the edge count and the IEEE-754 bit patterns of every
/// contact's position, normal and friction, in order (`-0.0` is folded into `0.0`). Two stances
/// have the same key iff they give bit-identical rays.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct StanceKey(Vec<u64>);

impl StanceKey {
    /// The key of `contacts` with `edges` friction-cone edges.
    pub fn new(contacts: &[Contact], edges: usize) -> Self {
        let bits = |x: f64| (x + 0.0).to_bits();
        let mut words = Vec::with_capacity(1 + 7 * contacts.len());
        words.push(edges as u64);
        for c in contacts {
            words.extend(c.position.iter().map(|&x| bits(x)));
            words.extend(c.normal.iter().map(|&x| bits(x)));
            words.push(bits(c.friction));
        }
        StanceKey(words)
    }

    /// The raw words of the key (edge count first).
    pub fn words(&self) -> &[u64] {
        &self.0
    }
}

/// Wrench cones computed once per stance and kept in insertion order (an [`IndexMap`]), so a
/// cone can also be referred to by its index. The key type `K` defaults to [`StanceKey`]; a
/// caller may use its own key (e.g. a support-interval id), in which case it is responsible for
/// never using one key for two different stances.
#[derive(Debug, Clone)]
pub struct ConeCache<K = StanceKey> {
    edges: usize,
    cones: IndexMap<K, WrenchCone>,
    hits: usize,
    misses: usize,
}

impl<K: Hash + Eq> ConeCache<K> {
    /// An empty cache whose cones use `edges` friction-cone edges per contact.
    pub fn new(edges: usize) -> Self {
        ConeCache {
            edges,
            cones: IndexMap::new(),
            hits: 0,
            misses: 0,
        }
    }

    /// The cone stored under `key`, computing it from `contacts` on first use; returns its
    /// index (insertion order) too. Errors (nothing is stored) if the cone cannot be computed.
    pub fn get_or_insert_full(
        &mut self,
        key: K,
        contacts: &[Contact],
    ) -> Result<(usize, &WrenchCone), PlannerError> {
        match self.cones.entry(key) {
            Entry::Occupied(e) => {
                self.hits += 1;
                let index = e.index();
                Ok((index, e.into_mut()))
            }
            Entry::Vacant(v) => {
                let cone = WrenchCone::from_contacts(contacts, self.edges)?;
                self.misses += 1;
                let index = v.index();
                Ok((index, v.insert(cone)))
            }
        }
    }

    /// The cone stored under `key`, computing it from `contacts` on first use.
    pub fn get_or_insert(
        &mut self,
        key: K,
        contacts: &[Contact],
    ) -> Result<&WrenchCone, PlannerError> {
        self.get_or_insert_full(key, contacts).map(|(_, c)| c)
    }

    /// The cone stored under `key`, if any.
    pub fn get(&self, key: &K) -> Option<&WrenchCone> {
        self.cones.get(key)
    }

    /// The cone with insertion index `index`, with its key.
    pub fn get_index(&self, index: usize) -> Option<(&K, &WrenchCone)> {
        self.cones.get_index(index)
    }

    /// The insertion index of `key`, if present.
    pub fn index_of(&self, key: &K) -> Option<usize> {
        self.cones.get_index_of(key)
    }

    /// All cached cones in insertion order.
    pub fn iter(&self) -> impl Iterator<Item = (&K, &WrenchCone)> {
        self.cones.iter()
    }

    /// Number of cached cones.
    pub fn len(&self) -> usize {
        self.cones.len()
    }

    /// Whether the cache is empty.
    pub fn is_empty(&self) -> bool {
        self.cones.is_empty()
    }

    /// Edge count used for new cones.
    pub fn edges(&self) -> usize {
        self.edges
    }

    /// Lookups answered from the cache.
    pub fn hits(&self) -> usize {
        self.hits
    }

    /// Lookups that computed a new cone.
    pub fn misses(&self) -> usize {
        self.misses
    }
}

impl ConeCache<StanceKey> {
    /// The cone of `contacts`, keyed by their exact geometry ([`StanceKey`]).
    pub fn cone_for(&mut self, contacts: &[Contact]) -> Result<&WrenchCone, PlannerError> {
        let key = StanceKey::new(contacts, self.edges);
        self.get_or_insert(key, contacts)
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;

    use super::super::test_support::stance;
    use super::*;

    #[test]
    fn repeated_stances_hit_the_cache() {
        let mut cache = ConeCache::new(4);
        let four = stance(&[0, 1, 2, 3], 1.0, &Vector3::z());
        let two = stance(&[1, 2], 1.0, &Vector3::z());
        for _ in 0..5 {
            assert_eq!(cache.cone_for(&four).unwrap().num_inequalities(), 32);
            assert_eq!(cache.cone_for(&two).unwrap().num_equalities(), 1);
        }
        assert_eq!((cache.len(), cache.hits(), cache.misses()), (2, 8, 2));
        assert_eq!(cache.index_of(&StanceKey::new(&two, 4)), Some(1));
        // Different friction is a different stance.
        let slippery = stance(&[0, 1, 2, 3], 0.5, &Vector3::z());
        cache.cone_for(&slippery).unwrap();
        assert_eq!(cache.len(), 3);
    }

    #[test]
    fn negative_zero_gives_the_same_key() {
        let a = stance(&[0], 1.0, &Vector3::z());
        let mut b = a.clone();
        b[0].normal.x = -0.0;
        assert_eq!(StanceKey::new(&a, 4), StanceKey::new(&b, 4));
        assert_ne!(StanceKey::new(&a, 4), StanceKey::new(&a, 5));
    }

    #[test]
    fn caller_keys_and_errors() {
        let mut cache: ConeCache<&str> = ConeCache::new(4);
        let three = stance(&[0, 1, 2], 1.0, &Vector3::z());
        let (i, c) = cache.get_or_insert_full("interval 3", &three).unwrap();
        assert_eq!((i, c.num_inequalities()), (0, 25));
        // A known key is not recomputed, whatever contacts come with it.
        assert_eq!(
            cache
                .get_or_insert("interval 3", &[])
                .unwrap()
                .num_inequalities(),
            25
        );
        assert!(matches!(
            cache.get_or_insert("empty", &[]),
            Err(PlannerError::EmptyStance)
        ));
        assert_eq!(cache.len(), 1);
        assert!(cache.get(&"empty").is_none());
    }
}
