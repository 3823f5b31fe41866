// The number of fields of an aggregate, counted without its field table: the largest brace initialiser list it
// accepts. The tests of the field tables (test_settings_key.cpp, tm/test_tm_members.cpp) compare a table's count with
// it, so that a field added to a struct but not to its table fails.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace whirl::test_util {

struct AnyField {
    template <class T>
    operator T() const;  // unevaluated only
};
template <class T, class... A>
auto braceInit(int) -> decltype(T{std::declval<A>()...}, std::true_type{});
template <class T, class...>
std::false_type braceInit(...);
template <class T, std::size_t... I>
constexpr bool initialisableWith(std::index_sequence<I...>) {
    return decltype(braceInit<T, decltype((void)I, AnyField{})...>(0))::value;
}
template <class T, std::size_t N = 0>
constexpr std::size_t aggregateFields() {
    static_assert(std::is_aggregate_v<T>, "settings structs are aggregates");
    if constexpr (N > 64) return N;
    else if constexpr (initialisableWith<T>(std::make_index_sequence<N + 1>{})) return aggregateFields<T, N + 1>();
    else return N;
}

}  // namespace whirl::test_util
