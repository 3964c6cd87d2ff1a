//! Where vehicles may start: no overlap with one another or an obstacle, and whether their
//! colliders meet.

use super::obstacle::Obstacle;
use super::options::{VehicleSpec, WorldError};
use crate::airframe::Shape;
use crate::models::{collision_shape, CollisionGeometry, RapierBody};
use rapier3d::prelude::{Group, InteractionGroups, InteractionTestMode, PhysicsWorld};

/// The bounding radius of a primitive about its frame's origin, m.
fn bounding_radius_m(shape: &Shape) -> f64 {
    match shape {
        Shape::Box { size_m } => size_m.norm() / 2.0,
        Shape::Sphere { radius_m } => *radius_m,
        Shape::Cylinder { radius_m, length_m } => radius_m.hypot(length_m / 2.0),
        Shape::Capsule { radius_m, length_m } => radius_m + length_m / 2.0,
    }
}

/// Refuses vehicles that start overlapping one another or an obstacle. The vehicles are swept
/// along x by their reach, so only near pairs are tested exactly.
pub(super) fn check_overlaps(
    vehicles: &[VehicleSpec],
    obstacles: &[Obstacle],
    vehicles_collide: bool,
) -> Result<(), WorldError> {
    let geometry: Vec<CollisionGeometry> = vehicles
        .iter()
        .map(|v| CollisionGeometry::new(&v.airframe))
        .collect();
    let mut order: Vec<usize> = (0..vehicles.len()).collect();
    let lo = |i: usize| vehicles[i].initial.position_earth_m.x - geometry[i].reach_m();
    order.sort_by(|a, b| lo(*a).total_cmp(&lo(*b)).then(a.cmp(b)));
    for (k, &i) in order.iter().enumerate() {
        if !vehicles_collide {
            break;
        }
        let (pi, ri) = (vehicles[i].initial.position_earth_m, geometry[i].reach_m());
        for &j in &order[k + 1..] {
            if lo(j) > pi.x + ri {
                break;
            }
            let pj = vehicles[j].initial.position_earth_m;
            if (pi - pj).norm() <= ri + geometry[j].reach_m()
                && geometry[i].overlaps(&vehicles[i].initial, &geometry[j], &vehicles[j].initial)
            {
                let (a, b) = (i.min(j), i.max(j));
                return Err(WorldError::Overlap {
                    vehicle: vehicles[b].name.clone(),
                    other: format!("vehicle '{}'", vehicles[a].name),
                });
            }
        }
    }
    for o in obstacles {
        let (shape, pose) = collision_shape(&o.primitive());
        let reach = bounding_radius_m(&o.shape);
        for (v, g) in vehicles.iter().zip(&geometry) {
            if (v.initial.position_earth_m - o.position_m).norm() <= reach + g.reach_m()
                && g.overlaps_shape(&v.initial, &shape, &pose)
            {
                return Err(WorldError::Overlap {
                    vehicle: v.name.clone(),
                    other: format!("obstacle '{}'", o.name),
                });
            }
        }
    }
    Ok(())
}

/// Puts `body`'s colliders in a group of their own that collides with everything else, when
/// the vehicles are not to collide with each other.
pub(super) fn keep_apart(world: &mut PhysicsWorld, body: &RapierBody, vehicles_collide: bool) {
    if vehicles_collide {
        return;
    }
    let groups = InteractionGroups::new(
        Group::GROUP_1,
        Group::ALL.difference(Group::GROUP_1),
        InteractionTestMode::And,
    );
    for c in body.colliders() {
        if let Some(collider) = world.colliders.get_mut(*c) {
            collider.set_collision_groups(groups);
        }
    }
}
