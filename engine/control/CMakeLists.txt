# Controller design and the per-sample control laws of paper section 2.5 (pole placement/RST, sign-integral
# laws, the cosine reference). The per-joint phase machines build on these in engine/motion.
reachstim_engine_library(control
  SOURCES polynomial.cpp pole_placement.cpp rst_controller.cpp cosine_reference.cpp sign_integral.cpp
  DEPENDS reachstim::identification)
