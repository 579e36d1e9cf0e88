// Test support for tests/demos: run a built tool (WB_BIN_DIR) in its own temporary directory,
// read CSV and JSON outputs back.
#ifndef WINDBORNE_TESTS_DEMOS_TOOL_RUNNER_H
#define WINDBORNE_TESTS_DEMOS_TOOL_RUNNER_H

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "json.h"

#ifndef WB_BIN_DIR
#error "WB_BIN_DIR must name the directory of the built tools (tests/CMakeLists.txt)"
#endif

namespace wb {
namespace testing_tools {

// A fresh empty directory, removed with its contents when the object dies.
class TempDir {
public:
	explicit TempDir(const std::string& stem)
	{
		std::string templ = (std::filesystem::temp_directory_path() / (stem + "_XXXXXX")).string();
		std::vector<char> buf(templ.begin(), templ.end());
		buf.push_back('\0');
		if (!::mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed for " + templ);
		m_path = buf.data();
	}
	~TempDir()
	{
		std::error_code ec;
		std::filesystem::remove_all(m_path, ec);
	}
	TempDir(const TempDir&) = delete;
	TempDir& operator=(const TempDir&) = delete;
	const std::string& path() const { return m_path; }
	std::string file(const std::string& name) const { return m_path + "/" + name; }
	// names of the entries in the directory (outputs and any temporaries), excluding the
	// captured stdout/stderr of the runner
	std::vector<std::string> entries() const
	{
		std::vector<std::string> out;
		for (const auto& e : std::filesystem::directory_iterator(m_path)) {
			const std::string n = e.path().filename().string();
			if (n != ".stdout" && n != ".stderr") out.push_back(n);
		}
		return out;
	}

private:
	std::string m_path;
};

struct ToolRun {
	int exitCode = -1;
	std::string out, err;
};

inline std::string quote(const std::string& s)
{
	std::string q = "'";
	for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
	return q + "'";
}

inline std::string readText(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	std::ostringstream os;
	os << in.rdbuf();
	return os.str();
}

// Runs the program at `path` with args... in the working directory `cwd`; stdout and stderr captured.
inline ToolRun runProgram(const std::string& path, const std::vector<std::string>& args, const TempDir& cwd)
{
	std::string cmd = "cd " + quote(cwd.path()) + " && " + quote(path);
	for (const std::string& a : args) cmd += " " + quote(a);
	cmd += " > .stdout 2> .stderr";
	const int status = std::system(cmd.c_str());
	ToolRun r;
	r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
	r.out = readText(cwd.file(".stdout"));
	r.err = readText(cwd.file(".stderr"));
	std::filesystem::remove(cwd.file(".stdout"));
	std::filesystem::remove(cwd.file(".stderr"));
	return r;
}

// Runs WB_BIN_DIR/<tool> args... with the working directory `cwd`; stdout and stderr captured.
inline ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const TempDir& cwd)
{
	return runProgram(std::string(WB_BIN_DIR) + "/" + tool, args, cwd);
}

// A CSV file as a header line and rows of numbers (every cell parsed strictly).
struct Csv {
	std::string header;
	std::vector<std::vector<double>> rows;
	std::vector<std::size_t> cellCounts;  // cells per row as written
};

inline Csv readCsv(const std::string& path)
{
	Csv csv;
	std::ifstream in(path);
	std::getline(in, csv.header);
	std::string line;
	while (std::getline(in, line)) {
		std::vector<double> row;
		std::stringstream ss(line);
		std::string cell;
		std::size_t n = 0;
		while (std::getline(ss, cell, ',')) {
			++n;
			char* end = nullptr;
			const double v = std::strtod(cell.c_str(), &end);
			row.push_back(end == cell.c_str() + cell.size() && !cell.empty() ? v : std::nan(""));
		}
		csv.cellCounts.push_back(n);
		csv.rows.push_back(row);
	}
	return csv;
}

inline Json readJson(const std::string& path) { return parseJson(readText(path)); }

}  // namespace testing_tools
}  // namespace wb

#endif
