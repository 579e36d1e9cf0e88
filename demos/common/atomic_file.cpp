#include "atomic_file.h"

#include <cstdio>
#include <unistd.h>

#include "windborne/errors.h"

namespace wb {

AtomicFile::AtomicFile(std::string path) : m_path(std::move(path))
{
	m_tmp = m_path + ".tmp." + std::to_string(::getpid());
	m_out.open(m_tmp, std::ios::binary | std::ios::trunc);
	if (!m_out) throw InputError("output file '" + m_path + "' cannot be created (is the directory there and writable?)");
	m_out.precision(17);
}

AtomicFile::~AtomicFile()
{
	if (!m_done) {
		m_out.close();
		std::remove(m_tmp.c_str());
	}
}

void AtomicFile::commit()
{
	m_out.flush();
	const bool ok = static_cast<bool>(m_out);
	m_out.close();
	if (!ok || std::rename(m_tmp.c_str(), m_path.c_str()) != 0) {
		std::remove(m_tmp.c_str());
		m_done = true;
		throw InputError("output file '" + m_path + "' could not be written");
	}
	m_done = true;
}

void writeFileAtomically(const std::string& path, const std::string& bytes)
{
	AtomicFile f(path);
	f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
	f.commit();
}

}  // namespace wb
