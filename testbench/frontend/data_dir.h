// ppconv — where ppconv finds the data it ships (vectors/, waves/, the scenes): beside its install
// prefix (PREFIX/share/ppconv/NAME, the executable in PREFIX/bin), else in the source tree it was
// built from. PPCONV_DATA_DIR, when set, is looked in first.
#pragma once
#include <string>

namespace ppconv {

// The folder NAME (e.g. "vectors"), or "" if none of the places holds it.
std::string find_data_dir(const std::string& name);

}  // namespace ppconv
