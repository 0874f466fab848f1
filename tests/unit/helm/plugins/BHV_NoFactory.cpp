// A library named like a behavior but without the createBehavior() factory.
extern "C" int notAFactory() { return 1; }
