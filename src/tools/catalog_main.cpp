// p2p_catalog [OUTPUT]: writes the node catalog (trees/catalog.xml) to OUTPUT, or to stdout.
#include <fstream>
#include <iostream>

#include "prompts_to_pavement/nav/catalog.hpp"

int main(int argc, char** argv) {
  if (argc > 2) {
    std::cerr << "usage: p2p_catalog [OUTPUT]   (e.g. p2p_catalog trees/catalog.xml)\n";
    return 2;
  }
  const std::string xml = p2p::nav::catalogXml();
  if (argc == 1) {
    std::cout << xml;
    return 0;
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << xml;
  if (!out) {
    std::cerr << "p2p_catalog: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
