// uMemWatch: posts the memory use of the mission's apps, read from /proc.
#include "UMemWatch.h"

int main(int argc, char* argv[]) {
  UMemWatch app;
  return app.Main(argc, argv, "uMemWatch");
}
