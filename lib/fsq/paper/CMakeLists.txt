# fsq_paper: the studies of Colagrossi, Antuono & Le Touze (2009) over the oracle core: Fig. 3 and
# Figs. 6-11, the maps beside Fig. 3, Tables I and II (docs/paper.md).
add_library(fsq_paper
  figures.cpp
  maps.cpp
  table1.cpp
  table2.cpp
  detail/domain_integral.cpp
  detail/exchanged_forms.cpp
)
target_link_libraries(fsq_paper PUBLIC fsq PRIVATE fsq_warnings OpenMP::OpenMP_CXX)
