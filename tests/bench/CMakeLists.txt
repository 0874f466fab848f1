add_subdirectory(ivp)
