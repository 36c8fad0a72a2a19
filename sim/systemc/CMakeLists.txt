# Placeholder: the SystemC shading-pipeline test benches go here.
