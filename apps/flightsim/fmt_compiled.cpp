// fmt's compiled part (its format-inl.h), once for the program: the files that format include
// only its declarations, instead of each compiling the whole implementation (FMT_HEADER_ONLY).
// Debian ships fmt as a shared library only, which would bring the shared libstdc++ the program
// links statically. The two templates fmt's header declares `extern` are instantiated here.
#include <fmt/format-inl.h>

FMT_BEGIN_NAMESPACE
namespace detail {
template auto thousands_sep_impl<char>(locale_ref) -> thousands_sep_result<char>;
template auto decimal_point_impl<char>(locale_ref) -> char;
}  // namespace detail
FMT_END_NAMESPACE
