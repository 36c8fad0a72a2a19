# Placeholder: the scene renderer (issue "Render a scene through the RTL") defines brdf_scene here.
add_library(brdf_scene INTERFACE)
