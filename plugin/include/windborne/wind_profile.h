// windborne: mean wind profiles of the atmospheric boundary layer (log law and power law) and the
// terrain categories of EN 1991-1-4 that set their roughness.
// World axes: X along-wind, Y up (height above ground y = 0), Z crosswind. SI units.
#ifndef WINDBORNE_WIND_PROFILE_H
#define WINDBORNE_WIND_PROFILE_H

#include <string>

#include <LinearMath/btVector3.h>

namespace wb {

// The shape of the mean speed U(y):
//   Log:   U(y) = U_ref ln((y - d)/z0) / ln((y_ref - d)/z0) for y > d + z0, else 0
//   Power: U(y) = U_ref (y / y_ref)^a for y > 0, else 0
enum class ProfileLaw { Log, Power };

// The terrain categories of EN 1991-1-4:2005, Table 4.1 (docs/models/wind-fields.md).
enum class TerrainCategory { Cat0, CatI, CatII, CatIII, CatIV };

// One row of EN 1991-1-4:2005 Table 4.1 and the power-law exponent fitted to it.
struct TerrainClass {
	const char* name;         // "0", "I", "II", "III", "IV"
	double z0;                // roughness length [m] (Table 4.1)
	double z_min;             // minimum height [m] (Table 4.1); the profile is constant below it in the standard
	double exponent;          // power-law exponent a [-] with the log law's ratio U(100 m) / U(10 m)
	const char* description;  // the terrain (Table 4.1, shortened)
};

// The row of a category.
const TerrainClass& terrainClass(TerrainCategory c);
// "0", "I", "II", "III" or "IV" (case-insensitive); throws InputError naming `parameter`.
TerrainCategory parseTerrainCategory(const std::string& text, const char* parameter = "terrain");

// A mean profile: speed U(y) [m/s] along a horizontal unit `direction`. Defaults: log law over
// terrain category II (z0 = 0.05 m), 20 m/s at the reference height 10 m.
struct WindProfileDef {
	ProfileLaw law = ProfileLaw::Log;
	double u_ref = 20.0;        // mean speed at y_ref [m/s], >= 0
	double y_ref = 10.0;        // reference height [m], > 0 (log law: > d + z0)
	double z0 = 0.05;           // roughness length [m], > 0 (log law)
	double d = 0.0;             // zero-plane displacement [m], >= 0 (log law)
	double exponent = 0.14;     // power-law exponent a [-], in [0, 1] (power law)
	btVector3 direction{1, 0, 0};  // horizontal, non-zero; normalised by WindProfile

	// The profile of a terrain category: z0 (log law) or the fitted exponent (power law) from
	// terrainClass(c), d = 0, along +X.
	static WindProfileDef forTerrain(TerrainCategory c, ProfileLaw law, double u_ref, double y_ref = 10.0);
};

// A validated mean profile (the one place WindProfileDef is checked).
class WindProfile {
public:
	explicit WindProfile(const WindProfileDef& def = {});  // throws wb::InputError
	const WindProfileDef& def() const { return m_def; }    // direction normalised
	// mean speed U(y) [m/s] at height y [m]
	double speed(double y) const;
	// u_air_W = U(y) direction [m/s]
	btVector3 velocity(double y) const { return speed(y) * m_def.direction; }
	// log law: u_star = kappa U_ref / ln((y_ref - d)/z0) [m/s], kappa = 0.41
	double frictionVelocity() const;
private:
	WindProfileDef m_def;
	double m_scale = 0.0;  // log law: U_ref / ln((y_ref - d)/z0)
};

}  // namespace wb

#endif
