// Determinism of the plugin path: a fixed 6DOF scene hashed after 3 s (after Box2D v3's
// determinism test). The constant is specific to this build setup (Debian 12 GCC 12, Bullet
// 3.24 float64, x86-64 without FMA; the same in Release and Debug); any change to Bullet, the
// compiler flags, the plugin or the QS3D model changes it (the 3 s tumbling scene with contacts
// amplifies round-off), and the constant must then be re-recorded deliberately.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "windborne/force_model.h"
#include "windborne/wind_field.h"
#include "world_test_context.h"

namespace wb {
namespace {

// FNV-1a, 64 bit
struct Fnv1a {
	std::uint64_t h = 14695981039346656037ull;
	void add(double v)
	{
		unsigned char b[sizeof(double)];
		std::memcpy(b, &v, sizeof v);
		for (unsigned char c : b)
		{
			h ^= c;
			h *= 1099511628211ull;
		}
	}
	// only the three components (btVector3 carries an unused fourth slot)
	void add(const btVector3& v)
	{
		add(v.x());
		add(v.y());
		add(v.z());
	}
	void add(const btQuaternion& q)
	{
		add(q.x());
		add(q.y());
		add(q.z());
		add(q.w());
	}
};

struct SceneResult {
	std::uint64_t hash;
	int impacts;
	double xMin, xMax;
};

// Five QS3D plates with different initial orientations in a uniform 20 m/s wind over the ground,
// with a box obstacle downwind; 3 s at 1/500 s.
SceneResult runScene()
{
	std::unique_ptr<ForceModel> model = makeForceModel("qs3d");
	UniformWind wind(btVector3(20, 0, 0));
	test::WorldTestContext ctx(model.get(), &wind);
	ctx.addStaticBox(btVector3(1.0, 2.0, 4.0), btVector3(12.0, 2.0, 0.0));
	for (int i = 0; i < 5; ++i)
	{
		PlateDef def;  // the reference plate, 1 x 1 x 0.0254 m, 3 kg
		def.x_WP = btVector3(0.0, 3.0 + 0.5 * i, -3.0 + 1.5 * i);
		const btQuaternion pitch(btVector3(0, 0, 1), -(10.0 + 20.0 * i) * SIMD_PI / 180);
		const btQuaternion yaw(btVector3(0, 1, 0), (-20.0 + 10.0 * i) * SIMD_PI / 180);
		const btQuaternion roll(btVector3(1, 0, 0), 0.1 * i);
		def.q_WP = (yaw * pitch * roll).normalized();
		ctx.addPlate(def);
	}
	ctx.run(1.0 / 500, 1500);
	SceneResult r{0, 0, 1e9, -1e9};
	Fnv1a h;
	for (int i = 0; i < 5; ++i)
	{
		const btRigidBody* b = ctx.plate(std::size_t(i)).body();
		h.add(b->getCenterOfMassPosition());
		h.add(b->getOrientation());
		h.add(b->getLinearVelocity());
		h.add(b->getAngularVelocity());
		r.impacts += ctx.plugin().impact(i).happened ? 1 : 0;
		r.xMin = std::min(r.xMin, b->getCenterOfMassPosition().x());
		r.xMax = std::max(r.xMax, b->getCenterOfMassPosition().x());
	}
	r.hash = h.h;
	return r;
}

TEST(Determinism, FixedSceneHash)
{
	const SceneResult a = runScene();
	const SceneResult b = runScene();
	std::printf("[measured] determinism scene hash 0x%016" PRIx64 ", %d impacts, x in [%.3f, %.3f] m\n", a.hash,
	            a.impacts, a.xMin, a.xMax);
	EXPECT_EQ(a.hash, b.hash);  // same process, same result
	// the scene is not trivial: the plates moved downwind and some of them hit something
	EXPECT_GT(a.xMax, 5.0);
	EXPECT_GE(a.impacts, 1);
	EXPECT_LT(a.xMin, 13.0);  // at least one plate is held up by the box (x in [11, 13] m)
	// recorded with this build (Debian 12 GCC 12, Bullet 3.24 float64, Release)
	const std::uint64_t recorded = 0x320478fdda5585ffull;  // re-recorded at 4c117c6 (QS3D in one pass)
	char got[32];
	std::snprintf(got, sizeof got, "0x%016" PRIx64, a.hash);
	EXPECT_EQ(a.hash, recorded) << "the scene hash is now " << got
	                            << ": if Bullet, the flags, the plugin or QS3D changed on purpose, re-record it here";
}

}  // namespace
}  // namespace wb
