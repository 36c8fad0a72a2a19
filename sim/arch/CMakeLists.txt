# Placeholder: the alternative architectures of the trade-off issue go here.
add_library(brdf_arch INTERFACE)
