// Keeps emnav_test_support non-empty before tests/support/ has sources.
