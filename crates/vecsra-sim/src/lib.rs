//! `vecsra-sim`: the deterministic, headless Rapier city.
//!
//! Owns the world built from a scenario file; drone dynamics and its flight controller; garden
//! beds, debris, vehicles, people, packages and zones; the perception model (camera class and
//! confidence from distance, angle and occlusion; clearance of flight segments by shape casts);
//! command execution with outcomes in simulated time; and the safety monitors.
//!
//! Must not: know about logic programs. It implements `vecsra-core`'s `Environment` trait;
//! `vecsra-core` never depends on it.

/// The fixed physics rate, in steps per simulated second.
pub const PHYSICS_HZ: u32 = 60;

#[cfg(test)]
mod tests {
    #[test]
    fn smoke_rapier_world_steps() {
        use rapier3d::prelude::*;
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let h = bodies.insert(RigidBodyBuilder::dynamic().translation(Vec3::new(0.0, 10.0, 0.0)));
        colliders.insert_with_parent(ColliderBuilder::ball(0.5), h, &mut bodies);
        let mut pipeline = PhysicsPipeline::new();
        let params = IntegrationParameters::default();
        let mut islands = IslandManager::new();
        let mut broad = BroadPhaseBvh::new();
        let mut narrow = NarrowPhase::new();
        let mut impulses = ImpulseJointSet::new();
        let mut multibody = MultibodyJointSet::new();
        let mut soft = SoftBodySet::new();
        let mut ccd = CCDSolver::new();
        for _ in 0..super::PHYSICS_HZ {
            pipeline.step(
                Vec3::new(0.0, -9.81, 0.0),
                &params,
                &mut islands,
                &mut broad,
                &mut narrow,
                &mut bodies,
                &mut colliders,
                &mut impulses,
                &mut multibody,
                &mut soft,
                &mut ccd,
                &(),
                &(),
            );
        }
        let y = bodies[h].translation().y;
        assert!(
            y < 10.0 - 4.0,
            "the ball should fall about 4.9 m in one second, at y = {y}"
        );
    }
}
