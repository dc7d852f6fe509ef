target_sources(zeroset_core PRIVATE root_solver.cpp auto_solver.cpp closed_form.cpp laguerre.cpp
               sturm.cpp newton_bisection.cpp reference_solver.cpp certified_roots.cpp)
