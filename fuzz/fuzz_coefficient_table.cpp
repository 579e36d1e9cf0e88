// libFuzzer target: the rotating-plate coefficient table reader (RotatingCoefficients::fromCsv,
// plugin/include/windborne/coefficients.h) on arbitrary file contents. A bad table must be a
// wb::InputError; a table that loads must give finite values at any rate.
#include "windborne/coefficients.h"
#include "windborne/errors.h"

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
	// the reader takes a path: the input goes to a file of this process
	static const std::string path = "/tmp/wb_fuzz_coefficients_" + std::to_string(getpid()) + ".csv";
	std::FILE* f = std::fopen(path.c_str(), "wb");
	if (!f)
		return 0;
	std::fwrite(data, 1, size, f);
	std::fclose(f);
	try
	{
		const wb::RotatingCoefficients c = wb::RotatingCoefficients::fromCsv(path);
		for (double w : {0.0, 0.3, 1.0, 2.5, 100.0, -0.7})
		{
			const wb::RotatingValues v = c.at(w);
			if (!std::isfinite(v.cd_mean) || !std::isfinite(v.cl_mean) || !std::isfinite(v.cm_mean) ||
			    !std::isfinite(v.cd_rms) || !std::isfinite(v.cl_rms) || !std::isfinite(v.cm_rms))
				std::abort();
		}
	}
	catch (const wb::InputError&)
	{
	}
	return 0;
}
