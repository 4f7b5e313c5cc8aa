//! The terminal workbench: view structs in, commands out. It knows nothing of the engine.
