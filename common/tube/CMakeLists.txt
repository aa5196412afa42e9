# The tube law of the 1D elastic tube: the one wall both tube models use (the fluid's tube-1d with
# its monolithic reference, the solid's tube-wall-1d), so neither solver links the other. Kept out
# of systole_common: the coupler and the adapter have no use for it.
add_library(systole_tube STATIC TubeLaw.cpp)
target_link_libraries(systole_tube PUBLIC systole_common)
