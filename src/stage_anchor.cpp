// Compiled into every stage library so that a stage whose sources are still
// being written links as an empty library instead of failing to configure.
namespace stegnav {
void stage_anchor() {}
}  // namespace stegnav
