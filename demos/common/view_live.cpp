#include "view_live.h"

#include <algorithm>

#include "cli.h"
#include "windborne/errors.h"

namespace wb {

LiveScene::LiveScene(const std::string& path) : m_config(readSceneConfig(path))
{
	m_scene = std::make_unique<Scene>(m_config.def);
	m_replay.source = path;
	m_replay.buildings = m_config.def.buildings;
	const Scene& s = *m_scene;
	for (int i = 0; i < s.plateCount() + s.sheetCount(); ++i)
	{
		const bool plate = i < s.plateCount();
		const Plate& p = plate ? s.plate(i) : s.sheet(i - s.plateCount());
		ReplayBody body;
		body.name = plate ? "plate " + std::to_string(i) : "sheet " + std::to_string(i - s.plateCount());
		body.geometry = p.geometry();
		body.colour = replayColour(i);
		m_replay.bodies.push_back(std::move(body));
	}
	if (m_replay.bodies.empty()) throw InputError(path + ": the scene has no plates or roof sheets: must have at least one");
	m_copied.assign(m_replay.bodies.size(), 0);
	m_replay.t_begin = 0;
	m_replay.t_end = m_config.duration;
	refresh();
}

double LiveScene::recordInterval() const
{
	return double(m_config.def.record_every) * m_config.def.dt;
}

void LiveScene::advanceTo(double t)
{
	try
	{
		m_scene->runUntil(std::min(t, m_config.duration));
	}
	catch (const SimulationError& e)
	{
		throw InputError("dt = " + formatNumber(m_config.def.dt) + " s: the simulation stopped: " + e.what() + " (use a smaller dt)");
	}
	refresh();
}

void LiveScene::refresh()
{
	const Scene& s = *m_scene;
	for (std::size_t i = 0; i < m_replay.bodies.size(); ++i)
	{
		const int k = int(i);
		const bool plate = k < s.plateCount();
		const std::vector<TrajectoryRow>& recorded = plate ? s.trajectory(k) : s.sheetTrajectory(k - s.plateCount());
		const btRigidBody* b = plate ? s.plate(k).body() : s.sheet(k - s.plateCount()).body();
		std::vector<FlightRow>& rows = m_replay.bodies[i].rows;
		// drop the previous current-state row, append the newly recorded rows, then the state now
		rows.resize(m_copied[i]);
		rows.insert(rows.end(), recorded.begin() + std::ptrdiff_t(m_copied[i]), recorded.end());
		m_copied[i] = recorded.size();
		if (rows.empty() || rows.back().step < s.steps()) rows.push_back(bodyStateRow(b, s.time(), s.steps()));
		if (plate)
		{
			const ImpactRecord& hit = s.impact(k);
			ReplayBody& body = m_replay.bodies[i];
			body.impact = hit.happened;
			body.t_impact = hit.t;
			body.x_impact = hit.x_WP;
		}
	}
}

}  // namespace wb
