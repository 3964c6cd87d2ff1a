//! Contacts as they start in a rapier world: who touched what, when, how hard and where.

use crate::models::vec_from_rapier;
use nalgebra::Vector3;
use rapier3d::prelude::{ColliderHandle, PhysicsWorld};
use std::collections::HashMap;

/// One contact as it started.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactEvent {
    /// When it started, s: the start of the step whose contact detection (on the poses at
    /// that time) first found the two touching.
    pub t_s: f64,
    /// The vehicle (the first of two vehicles, in the world's order).
    pub vehicle: String,
    /// What it touched: `ground`, an obstacle's name, or another vehicle's.
    pub other: String,
    /// The contact's impulse, N·s: summed over every step from its start while the two
    /// stay in touch, so the momentum it took (a step's impulse alone can be 0: rapier's
    /// solver pushes from the step after the two come within touching distance).
    pub impulse_ns: f64,
    /// Its deepest point, earth frame, m.
    pub position_earth_m: Vector3<f64>,
}

impl ContactEvent {
    /// A collision: with an obstacle or another vehicle (touching the ground is landing).
    pub fn is_collision(&self) -> bool {
        self.other != "ground"
    }
}

/// What a collider of a world belongs to, in the order a contact names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Part {
    Vehicle(usize),
    Obstacle(usize),
    Ground,
}

/// The pairs touching after the last step, to tell the contacts that start.
#[derive(Debug, Default)]
pub(crate) struct ContactTracker {
    owner: HashMap<ColliderHandle, Part>,
    /// The pairs touching, in order, each with the index of its event in the world's list.
    touching: Vec<((Part, Part), usize)>,
}

impl ContactTracker {
    /// Collider `c` belongs to `part`.
    pub(crate) fn add(&mut self, c: ColliderHandle, part: Part) {
        self.owner.insert(c, part);
    }

    /// Forgets `part`: its colliders, and the pairs it touches (a vehicle put back at its
    /// start touches anew).
    pub(crate) fn forget(&mut self, part: Part) {
        self.owner.retain(|_, p| *p != part);
        self.touching.retain(|((a, b), _)| *a != part && *b != part);
    }

    /// Adds the contacts that started in the step from `t_s` to `events`, in the order of
    /// their parts, each named by `name`, and the step's impulse to those that go on: the
    /// pairs whose deepest point is within `touch_m` (rapier's allowed linear error) of
    /// touching, where rapier's pairs also hold speculative contacts a little apart.
    pub(crate) fn after_step(
        &mut self,
        world: &PhysicsWorld,
        t_s: f64,
        name: &dyn Fn(Part) -> String,
        events: &mut Vec<ContactEvent>,
    ) {
        let touch_m = world.integration_parameters.allowed_linear_error();
        let mut now: Vec<(Part, Part, f64, Vector3<f64>)> = Vec::new();
        for pair in world.narrow_phase.contact_pairs() {
            let deepest = pair.find_deepest_contact();
            let impulse = pair.total_impulse_magnitude();
            // Touching, or pushed by the solver: a pair that rapier recycles (its relative
            // pose nearly unchanged since the narrow phase last ran) keeps the distance of
            // that update, which can be a speculative contact's a little apart while the
            // solver stops the two; its impulse says that it acted.
            let touching = deepest.is_some_and(|(_, c)| c.dist <= touch_m);
            if !(touching || impulse > 0.0) {
                continue;
            }
            let (Some(a), Some(b)) = (
                self.owner.get(&pair.collider1).copied(),
                self.owner.get(&pair.collider2).copied(),
            ) else {
                continue;
            };
            let point = deepest
                .and_then(|(_, c)| {
                    world
                        .colliders
                        .get(pair.collider1)
                        .map(|col| vec_from_rapier(col.position().transform_point(c.local_p1)))
                })
                .unwrap_or_else(Vector3::zeros);
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            now.push((a, b, impulse, point));
        }
        // A vehicle has a collider per primitive: its pairs with one part are one contact,
        // their impulses summed, at the deepest point of the first.
        now.sort_by_key(|x| (x.0, x.1));
        now.dedup_by(|later, first| {
            let same = (later.0, later.1) == (first.0, first.1);
            if same {
                first.2 += later.2;
            }
            same
        });
        let mut touching = Vec::new();
        for (a, b, impulse, point) in now {
            let index = match self.touching.binary_search_by_key(&(a, b), |(p, _)| *p) {
                Ok(k) => {
                    let index = self.touching[k].1;
                    if let Some(e) = events.get_mut(index) {
                        e.impulse_ns += impulse;
                    }
                    index
                }
                Err(_) => {
                    events.push(ContactEvent {
                        t_s,
                        vehicle: name(a),
                        other: name(b),
                        impulse_ns: impulse,
                        position_earth_m: point,
                    });
                    events.len() - 1
                }
            };
            touching.push(((a, b), index));
        }
        self.touching = touching;
    }
}
