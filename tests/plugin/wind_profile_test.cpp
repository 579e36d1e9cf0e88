// Mean wind profiles (plugin/src/wind_profile.cpp): the EN 1991-1-4 terrain table, the fitted
// power-law exponents, both laws against their formulas, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "windborne/errors.h"
#include "windborne/wind_field.h"
#include "windborne/wind_profile.h"

namespace wb {
namespace {

// EN 1991-1-4:2005, Table 4.1: z0 and z_min [m] of categories 0, I, II, III, IV
TEST(TerrainClass, RoughnessLengthsAndMinimumHeightsOfEn1991Table41)
{
	const double z0[5] = {0.003, 0.01, 0.05, 0.3, 1.0};
	const double zmin[5] = {1, 1, 2, 5, 10};
	const char* names[5] = {"0", "I", "II", "III", "IV"};
	for (int i = 0; i < 5; ++i)
	{
		const TerrainClass& t = terrainClass(static_cast<TerrainCategory>(i));
		EXPECT_EQ(t.z0, z0[i]) << names[i];
		EXPECT_EQ(t.z_min, zmin[i]) << names[i];
		EXPECT_EQ(std::string(t.name), names[i]);
		EXPECT_EQ(parseTerrainCategory(names[i]), static_cast<TerrainCategory>(i));
	}
	EXPECT_EQ(parseTerrainCategory("iii"), TerrainCategory::CatIII);
	try {
		parseTerrainCategory("V", "--terrain");
		ADD_FAILURE() << "V accepted";
	} catch (const InputError& e) {
		EXPECT_NE(std::string(e.what()).find("--terrain = V"), std::string::npos) << e.what();
	}
}

// the fitted exponent gives the log law's U(100 m) / U(10 m); rougher terrain, larger exponent
TEST(TerrainClass, PowerExponentMatchesLogLawSpeedRatio)
{
	double previous = 0;
	for (int i = 0; i < 5; ++i)
	{
		const TerrainCategory c = static_cast<TerrainCategory>(i);
		const WindProfile logLaw(WindProfileDef::forTerrain(c, ProfileLaw::Log, 20.0));
		const WindProfile power(WindProfileDef::forTerrain(c, ProfileLaw::Power, 20.0));
		EXPECT_NEAR(power.speed(100.0) / power.speed(10.0), logLaw.speed(100.0) / logLaw.speed(10.0), 1e-12);
		EXPECT_NEAR(power.speed(10.0), 20.0, 1e-12);
		EXPECT_GT(terrainClass(c).exponent, previous);
		previous = terrainClass(c).exponent;
	}
	// category II: ln(ln(2000) / ln(200)) / ln(10)
	EXPECT_NEAR(terrainClass(TerrainCategory::CatII).exponent, 0.15673, 1e-5);
}

TEST(WindProfile, LawsMatchFormulasAndProfileWindServesThem)
{
	WindProfileDef d;
	d.law = ProfileLaw::Log;
	d.u_ref = 30;
	d.y_ref = 15;
	d.z0 = 0.3;
	d.d = 2.0;
	const WindProfile logLaw(d);
	for (double y : {2.5, 5.0, 15.0, 80.0})
		EXPECT_NEAR(logLaw.speed(y), 30 * std::log((y - 2) / 0.3) / std::log(13 / 0.3), 1e-12) << y;
	EXPECT_EQ(logLaw.speed(2.2), 0.0);
	EXPECT_NEAR(logLaw.frictionVelocity(), 0.41 * 30 / std::log(13 / 0.3), 1e-14);
	d.law = ProfileLaw::Power;
	d.exponent = 0.22;
	d.direction = btVector3(0, 0, -2);
	const ProfileWind w(d);
	const btVector3 u = w.velocityAt(3.0, btVector3(100, 40, 7));
	EXPECT_NEAR(u.z(), -30 * std::pow(40.0 / 15.0, 0.22), 1e-12);
	EXPECT_EQ(u.x(), 0.0);
	EXPECT_EQ(u.y(), 0.0);
	EXPECT_EQ(w.velocityAt(0, btVector3(0, -1, 0)), btVector3(0, 0, 0));
	// the power law ignores z0 and d; the log law refuses a reference height inside the roughness
	d.law = ProfileLaw::Log;
	d.y_ref = 2.1;
	EXPECT_THROW(WindProfile{d}, InputError);
	d.law = ProfileLaw::Power;
	EXPECT_NO_THROW(WindProfile{d});
	d.exponent = 1.5;
	EXPECT_THROW(WindProfile{d}, InputError);
}

}  // namespace
}  // namespace wb
