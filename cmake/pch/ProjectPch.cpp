// The source of moos_pch, the target that owns the project's precompiled header
// (cmake/ProjectPch.cmake); it defines nothing.
