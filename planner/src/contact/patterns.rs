//! The swing patterns of a robot: the admissible ordered partitions of its legs into swing
//! groups (FORMULATION.md Decision 8), shared by the pattern gait encoding, the choice of encoding
//! ([`GaitEncoding::resolve`](super::GaitEncoding::resolve)) and the model-size estimate.

use crate::robot::Robot;

/// Admissible ordered partitions of the legs into swing groups (each group a singleton or allowed
/// to swing together), at most `limit` of them; `None` when there are more.
pub fn swing_patterns(robot: &Robot, limit: usize) -> Option<Vec<Vec<Vec<usize>>>> {
    fn rec(
        robot: &Robot,
        left: &mut [usize],
        cur: &mut Vec<Vec<usize>>,
        out: &mut Vec<Vec<Vec<usize>>>,
        limit: usize,
    ) -> bool {
        if left.is_empty() {
            out.push(cur.clone());
            return out.len() <= limit;
        }
        // Every non-empty subset of the remaining legs that may swing together, as the next group.
        let k = left.len();
        for mask in 1u32..(1u32 << k) {
            let group: Vec<usize> = (0..k)
                .filter(|b| mask & (1 << b) != 0)
                .map(|b| left[b])
                .collect();
            if group.len() > 1 && !robot.can_swing_together(&group) {
                continue;
            }
            let rest: Vec<usize> = (0..k)
                .filter(|b| mask & (1 << b) == 0)
                .map(|b| left[b])
                .collect();
            let mut rest = rest;
            cur.push(group);
            let ok = rec(robot, &mut rest, cur, out, limit);
            cur.pop();
            if !ok {
                return false;
            }
        }
        true
    }
    let n = robot.legs.len();
    if n > 16 {
        return None;
    }
    let mut out = Vec::new();
    let ok = rec(
        robot,
        &mut (0..n).collect::<Vec<usize>>(),
        &mut Vec::new(),
        &mut out,
        limit,
    );
    ok.then_some(out)
}

/// Most patterns per block the pattern encoding accepts.
pub const MAX_PATTERNS: usize = 2000;
