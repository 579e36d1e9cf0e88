// windborne demos: the seed's Fig 5 (Kakimpa et al. 2012) drawn from sweep flights, as wb_sweep
// and wb_seedfigs draw it: (a) Kx* = K g x / U^2 against Kt* = K g t / U with the Lin et al.
// (2006) fit and its +-0.134 band (drawn for Kt* <= 8 only: it turns unphysical past ~7) and the
// seed's Eq 24; (b) u/U against Kx* with u/U = 1 - exp(-sqrt(1.8 Kx*)) and its +-0.0814 band.
// Each flight is one thin line from the release (t >= 0) to the impact state.
#ifndef WINDBORNE_DEMOS_FIG5_PLOT_H
#define WINDBORNE_DEMOS_FIG5_PLOT_H

#include <string>

#include "canvas.h"
#include "plot.h"
#include "sweep_flights.h"

namespace wb {

class Fig5Plot {
public:
	Fig5Plot();
	// One flight in `colour`; a non-empty label puts it in the legend of panel (a) or (b).
	void addFlight(const SweepFlight& f, Rgb colour, const std::string& labelA = "", const std::string& labelB = "");
	// An entry of panel (b)'s legend with no line of its own (a reference value).
	void addNoteB(const std::string& label, Rgb colour);
	// The panels as drawn: the flights, the fits under them (bands) and on top (lines).
	Plot panelA() const;
	Plot panelB() const;
	// A colour bar right of the panels: colours[i] stands for values[i] (values ascending, the same
	// count, at least two), with a title such as "alpha0 [deg]" and numbered ticks.
	void setColourBar(const std::string& title, std::vector<double> values, std::vector<Rgb> colours);
	// Both panels side by side in the rectangle (x, y, w, h) [px], and the colour bar at its right
	// edge when one is set.
	void draw(Canvas& cv, int x, int y, int w, int h) const;

	// the panels' titles, axis labels and legend corners may be changed before drawing
	Plot a, b;

private:
	double m_ktMax = 0, m_kxMax = 0, m_uMax = 1.1;
	std::vector<PlotSeries> m_notesB;
	std::string m_barTitle;
	std::vector<double> m_barValues;
	std::vector<Rgb> m_barColours;
	void drawColourBar(Canvas& cv, int x, int y, int h) const;  // in a 110 px wide column
};

}  // namespace wb

#endif
