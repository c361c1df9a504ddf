# Tables of exploration runs, like the thesis' Table 4.3 (palpate report).
target_sources(palpate_evaluate PRIVATE
  src/experiment_table.cpp
)
