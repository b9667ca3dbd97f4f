//! The search tree: nodes as **bound changes**, not model copies, and the open-node queue.
//!
//! A node holds a shared, immutable chain of [`Link`]s back to the root; each link lists the
//! bound changes made there (the branching bound, and any bounds node propagation derived).
//! Bounds only tighten going down, so a node's box is the root box intersected with every change
//! on its chain: `l_j = max(l_j⁰, changes)`, `u_j = min(u_j⁰, changes)`. Siblings share their
//! parent's chain through `Rc`, so a node costs one link.
//!
//! Selection ([`OpenNodes`]): **depth-first plunging until the first incumbent** (a LIFO stack;
//! the preferred child is pushed last), then **best-bound** (a heap on the node's lower bound,
//! ties to the deeper node, then to the older node — a total order, so the search is
//! deterministic). Switching moves the stack into the heap.

use crate::relaxation::RelaxResult;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::rc::Rc;

/// One bound change: `lo ≤ x_col ≤ hi` intersected into the node's box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BoundChange {
    /// Column.
    pub col: usize,
    /// New lower bound (−∞ = unchanged).
    pub lo: f64,
    /// New upper bound (+∞ = unchanged).
    pub hi: f64,
}

/// The changes made at one node, and the link of its parent.
#[derive(Debug)]
pub(crate) struct Link {
    /// Bound changes at this node.
    pub changes: Vec<BoundChange>,
    /// The parent's link (`None` at the root).
    pub parent: Option<Rc<Link>>,
}

/// Appends `changes` to `parent` (no new link when there is nothing to record).
pub(crate) fn extend(parent: &Option<Rc<Link>>, changes: Vec<BoundChange>) -> Option<Rc<Link>> {
    if changes.is_empty() {
        return parent.clone();
    }
    Some(Rc::new(Link {
        changes,
        parent: parent.clone(),
    }))
}

/// Writes the box of the node whose chain is `link` into `lo`, `hi` (starting from the root box).
pub(crate) fn apply(
    link: &Option<Rc<Link>>,
    root_lo: &[f64],
    root_hi: &[f64],
    lo: &mut Vec<f64>,
    hi: &mut Vec<f64>,
) {
    lo.clear();
    lo.extend_from_slice(root_lo);
    hi.clear();
    hi.extend_from_slice(root_hi);
    let mut cur = link.as_ref();
    while let Some(l) = cur {
        for c in &l.changes {
            if let (Some(a), Some(b)) = (lo.get_mut(c.col), hi.get_mut(c.col)) {
                *a = a.max(c.lo);
                *b = b.min(c.hi);
            }
        }
        cur = l.parent.as_ref();
    }
}

/// How a node was created: the branching that produced it (for pseudocost updates).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Branch {
    /// Branched column.
    pub col: usize,
    /// True for the up branch `x ≥ ⌈v⌉`.
    pub up: bool,
    /// The parent's relaxation objective.
    pub parent_objective: f64,
    /// Distance from the parent's value to the new bound (`f` down, `1 − f` up).
    pub delta: f64,
    /// Strong branching already recorded this child's gain in the pseudocosts (so solving the
    /// child does not record it a second time).
    pub probed: bool,
}

/// An open node.
#[derive(Debug)]
pub(crate) struct Node {
    /// Creation number (unique, increasing).
    pub id: u64,
    /// Depth (root = 0).
    pub depth: u32,
    /// Lower bound on the node's objective (the parent's relaxation value; −∞ at the root).
    pub bound: f64,
    /// Its bound changes.
    pub link: Option<Rc<Link>>,
    /// The branching that created it.
    pub branch: Option<Branch>,
    /// The child's relaxation as strong branching solved it (its box before node
    /// propagation): reused when its point lies in the node's propagated box, where it is
    /// optimal too.
    pub probe: Option<Box<RelaxResult>>,
}

struct HeapNode(Node);

impl PartialEq for HeapNode {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for HeapNode {}
impl PartialOrd for HeapNode {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for HeapNode {
    /// "Greater" = popped first: smaller bound, then deeper, then older.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .0
            .bound
            .total_cmp(&self.0.bound)
            .then(self.0.depth.cmp(&other.0.depth))
            .then(other.0.id.cmp(&self.0.id))
    }
}

/// Open nodes: a depth-first stack until the first incumbent, a best-bound heap after (with
/// plunging: the preferred child of the last branching is taken next while its bound stays near
/// the best, [`OpenNodes::pop_plunging`]).
#[derive(Default)]
pub(crate) struct OpenNodes {
    stack: Vec<Node>,
    heap: BinaryHeap<HeapNode>,
    /// The preferred child of the last branching, in best-bound mode.
    plunge: Option<Node>,
    best_bound_mode: bool,
}

impl OpenNodes {
    /// Adds a node.
    pub fn push(&mut self, node: Node) {
        if self.best_bound_mode {
            self.heap.push(HeapNode(node));
        } else {
            self.stack.push(node);
        }
    }

    /// Adds the preferred child of a branching: in best-bound mode it is the plunging candidate
    /// of the next [`OpenNodes::pop_plunging`] (a candidate still held goes to the heap).
    pub fn push_preferred(&mut self, node: Node) {
        if self.best_bound_mode {
            if let Some(old) = self.plunge.replace(node) {
                self.heap.push(HeapNode(old));
            }
        } else {
            self.stack.push(node);
        }
    }

    /// The next node: the plunging candidate when its bound is at most
    /// `best + quotient·(cutoff − best)` (`best` the smallest open bound; `quotient` 0 never
    /// plunges), else the heap's best (or the stack's top before the first incumbent). SCIP's
    /// plunging rule; it keeps the LP's warm start near the last node.
    pub fn pop_plunging(&mut self, quotient: f64, cutoff: f64) -> Option<Node> {
        if let Some(n) = self.plunge.take() {
            let best = self.heap.peek().map_or(n.bound, |h| h.0.bound.min(n.bound));
            let room = cutoff - best;
            if quotient > 0.0 && room.is_finite() && n.bound <= best + quotient * room {
                return Some(n);
            }
            self.heap.push(HeapNode(n));
        }
        self.pop()
    }

    /// The next node to process.
    pub fn pop(&mut self) -> Option<Node> {
        if let Some(n) = self.plunge.take() {
            self.heap.push(HeapNode(n));
        }
        if self.best_bound_mode {
            self.heap.pop().map(|h| h.0)
        } else {
            self.stack.pop()
        }
    }

    /// Switches to best-bound selection (after the first incumbent); idempotent.
    pub fn switch_to_best_bound(&mut self) {
        if !self.best_bound_mode {
            self.best_bound_mode = true;
            for n in self.stack.drain(..) {
                self.heap.push(HeapNode(n));
            }
        }
    }

    /// Number of open nodes.
    pub fn len(&self) -> usize {
        self.stack.len() + self.heap.len() + usize::from(self.plunge.is_some())
    }

    /// The smallest bound of an open node (+∞ when empty).
    pub fn min_bound(&self) -> f64 {
        let h = self.heap.peek().map_or(f64::INFINITY, |n| n.0.bound);
        let h = self.plunge.as_ref().map_or(h, |n| h.min(n.bound));
        self.stack.iter().map(|n| n.bound).fold(h, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(id: u64, depth: u32, bound: f64) -> Node {
        Node {
            id,
            depth,
            bound,
            link: None,
            branch: None,
            probe: None,
        }
    }

    #[test]
    fn chain_intersects_changes() {
        let root_lo = vec![0.0, 0.0, -1.0];
        let root_hi = vec![1.0, 10.0, 1.0];
        let a = extend(
            &None,
            vec![BoundChange {
                col: 1,
                lo: 3.0,
                hi: f64::INFINITY,
            }],
        );
        let b = extend(
            &a,
            vec![
                BoundChange {
                    col: 1,
                    lo: f64::NEG_INFINITY,
                    hi: 7.0,
                },
                BoundChange {
                    col: 0,
                    lo: 1.0,
                    hi: 1.0,
                },
            ],
        );
        let c = extend(&b, vec![]);
        assert!(Rc::ptr_eq(
            c.as_ref().expect("link"),
            b.as_ref().expect("link")
        ));
        let (mut lo, mut hi) = (Vec::new(), Vec::new());
        apply(&c, &root_lo, &root_hi, &mut lo, &mut hi);
        assert_eq!(lo, vec![1.0, 3.0, -1.0]);
        assert_eq!(hi, vec![1.0, 7.0, 1.0]);
        apply(&a, &root_lo, &root_hi, &mut lo, &mut hi);
        assert_eq!(lo, vec![0.0, 3.0, -1.0]);
        assert_eq!(hi, vec![1.0, 10.0, 1.0]);
    }

    #[test]
    fn stack_then_best_bound() {
        let mut q = OpenNodes::default();
        q.push(node(1, 1, 5.0));
        q.push(node(2, 1, 3.0));
        q.push(node(3, 2, 4.0));
        assert_eq!(q.min_bound(), 3.0);
        assert_eq!(q.pop().map(|n| n.id), Some(3)); // LIFO
        q.switch_to_best_bound();
        q.push(node(4, 3, 3.0));
        q.push(node(5, 3, 3.0));
        q.push(node(6, 1, 1.0));
        assert_eq!(q.len(), 5);
        let order: Vec<u64> = std::iter::from_fn(|| q.pop().map(|n| n.id)).collect();
        // bound 1, then the bound-3 nodes deepest first (older first at equal depth), then 5.
        assert_eq!(order, vec![6, 4, 5, 2, 1]);
        assert_eq!(q.min_bound(), f64::INFINITY);
    }

    #[test]
    fn plunging_takes_the_preferred_child_while_its_bound_is_near_the_best() {
        let mut q = OpenNodes::default();
        q.switch_to_best_bound();
        q.push(node(1, 1, 10.0));
        // Cutoff 20, best 10: quotient 0.25 plunges up to bound 12.5.
        q.push_preferred(node(2, 2, 12.0));
        assert_eq!(q.len(), 2);
        assert_eq!(q.min_bound(), 10.0);
        assert_eq!(q.pop_plunging(0.25, 20.0).map(|n| n.id), Some(2));
        q.push_preferred(node(3, 3, 13.0));
        assert_eq!(q.pop_plunging(0.25, 20.0).map(|n| n.id), Some(1));
        // The candidate left for the heap is still open, and quotient 0 is pure best bound.
        q.push(node(4, 1, 14.0));
        q.push_preferred(node(5, 4, 13.5));
        assert_eq!(q.pop_plunging(0.0, 20.0).map(|n| n.id), Some(3));
        let order: Vec<u64> =
            std::iter::from_fn(|| q.pop_plunging(0.0, 20.0).map(|n| n.id)).collect();
        assert_eq!(order, vec![5, 4]);
        // Before the first incumbent the preferred child is the stack's top.
        let mut dfs = OpenNodes::default();
        dfs.push(node(6, 1, 1.0));
        dfs.push_preferred(node(7, 2, 9.0));
        assert_eq!(dfs.pop_plunging(0.25, f64::INFINITY).map(|n| n.id), Some(7));
    }
}
