# experience/: the contextual model on a problem whose answer is known, the warm start, two
# obstacle runs through one store; the SQLite experience store: bit-exact round trips, another problem's store
# refused, damaged and foreign files refused without a crash, several processes creating and
# appending to one new store at once, a locked store refused and nothing half-written.
wbtune_add_test(test_experience
  SOURCES
    test_experience_store.cpp
    test_contextual_model.cpp
  DEPS wbtune_experience wbtune_optim
  TIMEOUT 120)
