// The bodies' ParaView series: the files are well-formed XML with the right numbers of points,
// cells and time steps, and carry the trajectory rows' values exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "paraview_output.h"
#include "tool_runner.h"
#include "trajectory_csv.h"

namespace wb {
namespace {

using testing_tools::readText;
using testing_tools::runTool;
using testing_tools::TempDir;

// A tiny XML reader: every element's name and attributes in document order, checking that the
// tags nest and close properly (no comments, CDATA or entities needed here); stops at the raw
// appended block, whose start offset it returns in `appended` (npos if none).
struct Element
{
	std::string name;
	std::map<std::string, std::string> attr;
	std::string text;  // character data directly inside (for ascii DataArrays)
};

std::vector<Element> parseXml(const std::string& s, std::size_t& appended)
{
	std::vector<Element> out;
	std::vector<std::string> open;
	std::vector<std::size_t> openIndex;
	appended = std::string::npos;
	std::size_t at = s.find('<');
	while (at != std::string::npos)
	{
		const std::size_t end = s.find('>', at);
		if (end == std::string::npos) throw std::runtime_error("unterminated tag");
		std::string tag = s.substr(at + 1, end - at - 1);
		const std::size_t next = s.find('<', end);
		if (tag[0] == '/')
		{
			if (open.empty() || open.back() != tag.substr(1)) throw std::runtime_error("mismatched </" + tag.substr(1) + ">");
			open.pop_back();
			openIndex.pop_back();
		}
		else if (tag[0] != '?')
		{
			const bool selfClosing = tag.back() == '/';
			if (selfClosing) tag.pop_back();
			std::istringstream in(tag);
			Element e;
			in >> e.name;
			std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
			for (std::size_t p = 0; (p = rest.find('=', p)) != std::string::npos;)
			{
				std::size_t k = rest.rfind(' ', p);
				const std::string key = rest.substr(k + 1, p - k - 1);
				const std::size_t q0 = rest.find('"', p), q1 = rest.find('"', q0 + 1);
				e.attr[key] = rest.substr(q0 + 1, q1 - q0 - 1);
				p = q1 + 1;
			}
			if (!selfClosing && next != std::string::npos) e.text = s.substr(end + 1, next - end - 1);
			out.push_back(e);
			if (e.name == "AppendedData")
			{
				appended = s.find('_', end) + 1;
				open.push_back(e.name);
				openIndex.push_back(out.size() - 1);
				const std::size_t close = s.rfind("</AppendedData>");
				if (close == std::string::npos) throw std::runtime_error("no </AppendedData>");
				at = close;
				continue;
			}
			if (!selfClosing)
			{
				open.push_back(e.name);
				openIndex.push_back(out.size() - 1);
			}
		}
		at = next;
	}
	if (!open.empty()) throw std::runtime_error("unclosed <" + open.back() + ">");
	return out;
}

const Element& find(const std::vector<Element>& xml, const std::string& name, const std::string& arrayName = "")
{
	for (const Element& e : xml)
		if (e.name == name && (arrayName.empty() || (e.attr.count("Name") && e.attr.at("Name") == arrayName))) return e;
	throw std::runtime_error("no <" + name + "> " + arrayName);
}

std::vector<double> numbers(const std::string& text)
{
	std::istringstream in(text);
	std::vector<double> v;
	for (double x; in >> x;) v.push_back(x);
	return v;
}

// the Float64 values of an appended array (UInt64 byte count, then the data)
std::vector<double> appendedDoubles(const std::string& s, std::size_t base, const Element& e)
{
	const std::size_t at = base + std::stoul(e.attr.at("offset"));
	std::uint64_t bytes;
	std::memcpy(&bytes, s.data() + at, 8);
	std::vector<double> v(bytes / 8);
	std::memcpy(v.data(), s.data() + at + 8, bytes);
	return v;
}

std::vector<FlightRow> rows(int n, double dt, double x0)
{
	std::vector<FlightRow> out;
	for (int k = 0; k < n; ++k)
	{
		FlightRow r;
		r.t = k * dt;
		r.x_WP = btVector3(x0 + 0.7 * k, 10 - 0.1 * k * k, 0.01 * k);
		r.q_WP = btQuaternion(btVector3(0, 0, 1), 0.3 * k);
		r.v_WP = btVector3(1.0 / 3 + k, -0.2 * k, 0.05);
		r.w_WP = btVector3(0, 0, -2.0 / 7 * k);
		r.F_W = btVector3(3 + k, 1.0 / 9, -k);
		r.M_W = btVector3(0, 0, 0.125 * k);
		out.push_back(r);
	}
	return out;
}

TEST(ParaViewOutput, TrajectoriesVtpHoldsOnePolylinePerBodyWithTheRowsValues)
{
	const std::vector<FlightRow> a = rows(5, 0.01, 0), b = rows(3, 0.01, 5);
	PlateGeometry g;
	std::size_t appended;
	const std::vector<Element> xml = parseXml(trajectoriesVtp({{g, &a}, {g, &b}}), appended);
	const Element& piece = find(xml, "Piece");
	EXPECT_EQ(piece.attr.at("NumberOfPoints"), "8");
	EXPECT_EQ(piece.attr.at("NumberOfLines"), "2");
	EXPECT_EQ(numbers(find(xml, "DataArray", "offsets").text), (std::vector<double>{5, 8}));
	EXPECT_EQ(numbers(find(xml, "DataArray", "body_id").text), (std::vector<double>{0, 1}));
	const std::vector<double> t = numbers(find(xml, "DataArray", "time").text);
	const std::vector<double> w = numbers(find(xml, "DataArray", "angular_velocity").text);
	const std::vector<double> f = numbers(find(xml, "DataArray", "force").text);
	const std::vector<double> p = numbers(find(xml, "DataArray", "position").text);
	ASSERT_EQ(t.size(), 8u);
	ASSERT_EQ(w.size(), 24u);
	for (int k = 0; k < 8; ++k)
	{
		const FlightRow& r = k < 5 ? a[std::size_t(k)] : b[std::size_t(k - 5)];
		EXPECT_EQ(t[std::size_t(k)], r.t);
		EXPECT_EQ(w[std::size_t(3 * k + 2)], r.w_WP.z());
		EXPECT_EQ(f[std::size_t(3 * k + 1)], r.F_W.y());
		EXPECT_EQ(p[std::size_t(3 * k)], r.x_WP.x());
	}
}

TEST(ParaViewOutput, BodySeriesHasOneFilePerIntervalWithBoxesAndTheRowsLoads)
{
	TempDir dir("pvd_bodies");
	const std::vector<FlightRow> a = rows(11, 0.01, 0), b = rows(11, 0.01, 5);
	PlateGeometry g;
	g.length = 2;
	// every 0.03 s from 0: rows 0, 3, 6, 9 and the last row 10
	const long n = writeParaViewFlights(dir.file("pv"), {{g, &a}, {g, &b}}, 0.03);
	EXPECT_EQ(n, 5);
	std::size_t appended;
	const std::vector<Element> pvd = parseXml(readText(dir.file("pv/bodies.pvd")), appended);
	std::vector<std::string> files;
	std::vector<double> times;
	for (const Element& e : pvd)
		if (e.name == "DataSet")
		{
			files.push_back(e.attr.at("file"));
			times.push_back(std::stod(e.attr.at("timestep")));
		}
	ASSERT_EQ(files.size(), 5u);
	const int rowOf[] = {0, 3, 6, 9, 10};
	for (int k = 0; k < 5; ++k)
	{
		const FlightRow& r = a[std::size_t(rowOf[k])];
		EXPECT_EQ(times[std::size_t(k)], r.t);
		const std::string text = readText(dir.file("pv/" + files[std::size_t(k)]));
		const std::vector<Element> xml = parseXml(text, appended);
		const Element& piece = find(xml, "Piece");
		EXPECT_EQ(piece.attr.at("NumberOfPoints"), "16");  // two boxes of 8 corners
		EXPECT_EQ(piece.attr.at("NumberOfPolys"), "12");    // of 6 faces
		ASSERT_NE(appended, std::string::npos);
		const std::vector<double> force = appendedDoubles(text, appended, find(xml, "DataArray", "force"));
		const std::vector<double> spin = appendedDoubles(text, appended, find(xml, "DataArray", "angular_velocity"));
		ASSERT_EQ(force.size(), 36u);  // 12 faces x 3
		EXPECT_EQ(force[0], r.F_W.x());
		EXPECT_EQ(force[2], r.F_W.z());
		EXPECT_EQ(spin[3 * 6 + 2], b[std::size_t(rowOf[k])].w_WP.z());  // the second body's first face
	}
	EXPECT_TRUE(std::filesystem::exists(dir.file("pv/trajectories.vtp")));
}

TEST(ParaViewOutput, WbFlightPvdTrajectoryEqualsItsCsv)
{
	TempDir dir("pvd_flight");
	const auto r = runTool("wb_flight", {"--duration", "0.3", "--pvd", "pv", "--pvd-every", "0.1"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	const std::vector<FlightRow> csv = readTrajectoryCsv(dir.file("traj.csv"));
	std::size_t appended;
	const std::vector<Element> xml = parseXml(readText(dir.file("pv/trajectories.vtp")), appended);
	EXPECT_EQ(find(xml, "Piece").attr.at("NumberOfPoints"), std::to_string(csv.size()));
	const std::vector<double> v = numbers(find(xml, "DataArray", "velocity").text);
	ASSERT_EQ(v.size(), 3 * csv.size());
	for (std::size_t k = 0; k < csv.size(); ++k) EXPECT_EQ(v[3 * k + 1], csv[k].v_WP.y()) << k;
	// 0, 0.1, 0.2, 0.3 s: four body files
	const std::vector<Element> pvd = parseXml(readText(dir.file("pv/bodies.pvd")), appended);
	EXPECT_EQ(std::count_if(pvd.begin(), pvd.end(), [](const Element& e) { return e.name == "DataSet"; }), 4);
}

TEST(ParaViewOutput, WbFlightRefusesPvdFolderWithoutParentBeforeTheFlight)
{
	TempDir dir("pvd_flight");
	const auto r = runTool("wb_flight", {"--pvd", "no/such/folder"}, dir);
	EXPECT_EQ(r.exitCode, 2);
	EXPECT_NE(r.err.find("--pvd = 'no/such/folder'"), std::string::npos) << r.err;
	EXPECT_TRUE(dir.entries().empty());  // no trajectory, summary or plot
}

TEST(ParaViewOutput, WbScenePvdHasOnePolylinePerPlateAndFilesEvery50Ms)
{
	TempDir dir("pvd_scene");
	const auto r = runTool("wb_scene", {"--plates", "2", "--duration", "0.2", "--out", ".", "--pvd", "pv"}, dir);
	ASSERT_EQ(r.exitCode, 0) << r.err;
	std::size_t appended;
	const std::vector<Element> xml = parseXml(readText(dir.file("pv/trajectories.vtp")), appended);
	EXPECT_EQ(find(xml, "Piece").attr.at("NumberOfLines"), "2");
	// rows every 5 ms from 0 to 0.195 s: body files at 0, 0.05, 0.1, 0.15 and the last row
	const std::vector<FlightRow> csv = readTrajectoryCsv(dir.file("scene_plate_00.csv"));
	EXPECT_EQ(find(xml, "Piece").attr.at("NumberOfPoints"), std::to_string(2 * csv.size()));
	const std::vector<Element> pvd = parseXml(readText(dir.file("pv/bodies.pvd")), appended);
	std::vector<double> times;
	for (const Element& e : pvd)
		if (e.name == "DataSet") times.push_back(std::stod(e.attr.at("timestep")));
	ASSERT_EQ(times.size(), 5u);
	EXPECT_NEAR(times[1], 0.05, 1e-12);
	EXPECT_EQ(times.back(), csv.back().t);
}

}  // namespace
}  // namespace wb
