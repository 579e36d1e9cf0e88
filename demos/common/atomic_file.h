// windborne demos: output files that are either complete or absent.
#ifndef WINDBORNE_DEMOS_ATOMIC_FILE_H
#define WINDBORNE_DEMOS_ATOMIC_FILE_H

#include <fstream>
#include <string>

namespace wb {

// Writes to "<path>.tmp.<pid>" and renames onto `path` in commit(). If the object is destroyed
// without commit() (an error, an exception), the temporary file is removed and `path` is left
// untouched: no half-written output ever appears under the final name.
class AtomicFile {
public:
	explicit AtomicFile(std::string path);  // throws wb::InputError if the file cannot be created
	~AtomicFile();
	AtomicFile(const AtomicFile&) = delete;
	AtomicFile& operator=(const AtomicFile&) = delete;

	std::ofstream& stream() { return m_out; }
	const std::string& path() const { return m_path; }
	void commit();  // flush, close, rename; throws wb::InputError on I/O failure

private:
	std::string m_path, m_tmp;
	std::ofstream m_out;
	bool m_done = false;
};

// Writes a whole binary or text buffer atomically.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace wb

#endif
