//! The tangent visibility graph and Dijkstra's search over it.

use super::path::{ExactPath, PathPiece};
use super::tangent::{bitangents, point_tangents, OnCircle};
use shepherd_geom::math::Vec2;
use shepherd_geom::{point_segment_distance, Circle};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::TAU;

/// Relative tolerance for "touching is not entering": tangent segments touch their own circles
/// at distance `r` up to rounding.
const REL_EPS: f64 = 1e-9;

fn eps(r: f64) -> f64 {
    REL_EPS * r.max(1.0)
}

/// Whether `p` is strictly inside `c` beyond the touching tolerance: `|p − c| < r − eps(r)`.
/// The one inside-test of the graph (tangent points, endpoints).
pub(crate) fn strictly_inside(p: Vec2, c: &Circle) -> bool {
    p.distance(c.center) < c.radius - eps(c.radius)
}

#[derive(Debug, Clone, Copy)]
enum Edge {
    Segment,
    /// Along `circle`, starting at the source node's angle, sweeping `sweep` (signed).
    Arc {
        circle: usize,
        sweep: f64,
    },
}

#[derive(Debug, Clone, Copy)]
struct Node {
    pos: Vec2,
    /// `(circle, angle)` for tangent points.
    on: Option<(usize, f64)>,
}

pub(crate) struct Graph<'a> {
    circles: &'a [Circle],
    nodes: Vec<Node>,
    adj: Vec<Vec<(usize, f64, Edge)>>,
}

impl<'a> Graph<'a> {
    /// Node 0 is `start`, node 1 is `target`.
    pub(crate) fn build(start: Vec2, target: Vec2, circles: &'a [Circle]) -> Self {
        let mut g = Graph {
            circles,
            nodes: vec![
                Node {
                    pos: start,
                    on: None,
                },
                Node {
                    pos: target,
                    on: None,
                },
            ],
            adj: vec![Vec::new(), Vec::new()],
        };
        g.try_segment(0, 1);
        for (i, c) in circles.iter().enumerate() {
            for endpoint in [0, 1] {
                if let Some(ts) = point_tangents(g.nodes[endpoint].pos, c, eps(c.radius)) {
                    for t in ts {
                        if let Some(n) = g.try_node(i, t) {
                            g.try_segment(endpoint, n);
                        }
                    }
                }
            }
        }
        for i in 0..circles.len() {
            for j in i + 1..circles.len() {
                for (p, q) in bitangents(&circles[i], &circles[j]) {
                    if !g.segment_free(p.pos, q.pos)
                        || g.inside_other(p.pos, i)
                        || g.inside_other(q.pos, j)
                    {
                        continue;
                    }
                    let a = g.push(Node {
                        pos: p.pos,
                        on: Some((i, p.angle)),
                    });
                    let b = g.push(Node {
                        pos: q.pos,
                        on: Some((j, q.angle)),
                    });
                    g.link(a, b, p.pos.distance(q.pos), Edge::Segment);
                }
            }
        }
        g.add_arcs();
        g
    }

    fn push(&mut self, n: Node) -> usize {
        self.nodes.push(n);
        self.adj.push(Vec::new());
        self.nodes.len() - 1
    }

    fn link(&mut self, a: usize, b: usize, len: f64, e: Edge) {
        let back = match e {
            Edge::Segment => Edge::Segment,
            Edge::Arc { circle, sweep } => Edge::Arc {
                circle,
                sweep: -sweep,
            },
        };
        self.adj[a].push((b, len, e));
        self.adj[b].push((a, len, back));
    }

    fn inside_other(&self, p: Vec2, own: usize) -> bool {
        self.circles
            .iter()
            .enumerate()
            .any(|(k, c)| k != own && strictly_inside(p, c))
    }

    fn try_node(&mut self, circle: usize, t: OnCircle) -> Option<usize> {
        if self.inside_other(t.pos, circle) {
            return None;
        }
        Some(self.push(Node {
            pos: t.pos,
            on: Some((circle, t.angle)),
        }))
    }

    fn segment_free(&self, a: Vec2, b: Vec2) -> bool {
        self.circles
            .iter()
            .all(|c| point_segment_distance(c.center, a, b) >= c.radius - eps(c.radius))
    }

    fn try_segment(&mut self, a: usize, b: usize) {
        let (pa, pb) = (self.nodes[a].pos, self.nodes[b].pos);
        if self.segment_free(pa, pb) {
            self.link(a, b, pa.distance(pb), Edge::Segment);
        }
    }

    /// Whether the counter-clockwise arc of circle `i` from angle `from` sweeping `sweep`
    /// enters another circle. Its end points are outside every other circle (nodes inside one
    /// are never created), so if it enters circle `k` it contains the whole arc of `i` inside
    /// `k`, and in particular that arc's midpoint, the direction of `k`'s centre.
    fn arc_blocked(&self, i: usize, from: f64, sweep: f64) -> bool {
        let ci = &self.circles[i];
        self.circles.iter().enumerate().any(|(k, ck)| {
            if k == i {
                return false;
            }
            let v = ck.center - ci.center;
            let d = v.length();
            if d >= ci.radius + ck.radius - eps(ck.radius) || d + ck.radius <= ci.radius {
                return false; // disjoint, or `k` nested inside `i`
            }
            if d + ci.radius <= ck.radius || d == 0.0 {
                return true; // `i` inside `k` (no node can exist; be safe)
            }
            let rel = (v.y.atan2(v.x) - from).rem_euclid(TAU);
            rel < sweep
        })
    }

    fn add_arcs(&mut self) {
        let mut per_circle: Vec<Vec<(f64, usize)>> = vec![Vec::new(); self.circles.len()];
        for (n, node) in self.nodes.iter().enumerate() {
            if let Some((c, a)) = node.on {
                per_circle[c].push((a.rem_euclid(TAU), n));
            }
        }
        for (c, list) in per_circle.iter_mut().enumerate() {
            if list.len() < 2 {
                continue;
            }
            list.sort_by(|x, y| x.0.total_cmp(&y.0));
            for k in 0..list.len() {
                let (a0, n0) = list[k];
                let (a1, n1) = list[(k + 1) % list.len()];
                let sweep = (a1 - a0).rem_euclid(TAU);
                if !self.arc_blocked(c, a0, sweep) {
                    let len = self.circles[c].radius * sweep;
                    self.link(n0, n1, len, Edge::Arc { circle: c, sweep });
                }
            }
        }
    }

    /// Dijkstra from node 0 to node 1.
    pub(crate) fn shortest(&self) -> Option<ExactPath> {
        let n = self.nodes.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev: Vec<Option<(usize, Edge)>> = vec![None; n];
        let mut heap = BinaryHeap::new();
        dist[0] = 0.0;
        heap.push(Entry(0.0, 0));
        while let Some(Entry(d, u)) = heap.pop() {
            if d > dist[u] {
                continue;
            }
            if u == 1 {
                break;
            }
            for &(v, len, e) in &self.adj[u] {
                let nd = d + len;
                if nd < dist[v] {
                    dist[v] = nd;
                    prev[v] = Some((u, e));
                    heap.push(Entry(nd, v));
                }
            }
        }
        if !dist[1].is_finite() {
            return None;
        }
        let mut pieces = Vec::new();
        let mut v = 1;
        while let Some((u, e)) = prev[v] {
            pieces.push(self.piece(u, v, e));
            v = u;
        }
        pieces.reverse();
        Some(ExactPath {
            length: dist[1],
            pieces,
        })
    }

    fn piece(&self, u: usize, v: usize, e: Edge) -> PathPiece {
        match e {
            Edge::Segment => PathPiece::Segment {
                from: self.nodes[u].pos,
                to: self.nodes[v].pos,
            },
            Edge::Arc { circle, sweep } => {
                let c = &self.circles[circle];
                let start_angle = self.nodes[u].on.map_or(0.0, |(_, a)| a);
                PathPiece::Arc {
                    center: c.center,
                    radius: c.radius,
                    start_angle,
                    sweep,
                }
            }
        }
    }
}

/// Min-heap entry ordered by distance.
#[derive(Debug, Clone, Copy)]
struct Entry(f64, usize);

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .0
            .total_cmp(&self.0)
            .then_with(|| other.1.cmp(&self.1))
    }
}
