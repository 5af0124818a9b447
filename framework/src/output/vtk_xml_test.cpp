// Tests of the VTK XML writer (rotorlab/vtk_xml.hpp). The base64 strings of the exact-text test
// were made independently with Python's struct and base64 modules.
#include <rotorlab/error.hpp>
#include <rotorlab/vtk_xml.hpp>

#include <gtest/gtest.h>

#include <cstring>

using namespace rotorlab;

TEST(VtkXml, Base64MatchesRfc4648AndRoundTrips) {
  // RFC 4648 §10 test vectors
  const char* plain[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
  const char* coded[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(base64_encode(plain[i], std::strlen(plain[i])), coded[i]);
    EXPECT_EQ(base64_decode(coded[i]), plain[i]);
  }
  std::string all;
  for (int c = 0; c < 256; ++c) all += static_cast<char>(c);
  for (std::size_t n = 0; n <= all.size(); n += 37) EXPECT_EQ(base64_decode(base64_encode(all.data(), n)), all.substr(0, n));
  try {
    base64_decode("Zm9*");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "base64: character '*' at 3 is not in the alphabet");
  }
  EXPECT_THROW(base64_decode("Zm9"), Error);
}

TEST(VtkXml, TinyPolyDataHasTheExactText) {
  VtkDataset d;
  d.add_point(Vec3(0, 0, 0));
  d.add_point(Vec3(1, 0, 0));
  EXPECT_EQ(d.add_cell(VtkCellType::kPolyLine, {0, 1}), 0);
  d.add_point_array("gamma", 1, {1.5, -2.0});
  d.add_cell_array("v", 3, {1, 2, 3});
  EXPECT_EQ(d.xml(),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            "  <PolyData>\n"
            "    <Piece NumberOfPoints=\"2\" NumberOfVerts=\"0\" NumberOfLines=\"1\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
            "      <PointData>\n"
            "        <DataArray type=\"Float64\" Name=\"gamma\" format=\"binary\">\n"
            "          EAAAAAAAAAAAAAAAAAD4PwAAAAAAAADA\n"
            "        </DataArray>\n"
            "      </PointData>\n"
            "      <CellData>\n"
            "        <DataArray type=\"Float64\" Name=\"v\" NumberOfComponents=\"3\" format=\"binary\">\n"
            "          GAAAAAAAAAAAAAAAAADwPwAAAAAAAABAAAAAAAAACEA=\n"
            "        </DataArray>\n"
            "      </CellData>\n"
            "      <Points>\n"
            "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"binary\">\n"
            "          MAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAAAAAAAAAAAAAAA=\n"
            "        </DataArray>\n"
            "      </Points>\n"
            "      <Lines>\n"
            "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">\n"
            "          CAAAAAAAAAAAAAAAAQAAAA==\n"
            "        </DataArray>\n"
            "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">\n"
            "          BAAAAAAAAAACAAAA\n"
            "        </DataArray>\n"
            "      </Lines>\n"
            "      <Polys>\n"
            "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">\n"
            "          AAAAAAAAAAA=\n"
            "        </DataArray>\n"
            "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">\n"
            "          AAAAAAAAAAA=\n"
            "        </DataArray>\n"
            "      </Polys>\n"
            "    </Piece>\n"
            "  </PolyData>\n"
            "</VTKFile>\n");
}

TEST(VtkXml, SinglePrecisionWritesFloat32) {
  VtkDataset d(VtkDataset::Kind::kPolyData, VtkDataset::Precision::kFloat32);
  d.add_point(Vec3(0, 0, 0));
  d.add_point(Vec3(1, 0, 0));
  d.add_cell(VtkCellType::kPolyLine, {0, 1});
  d.add_point_array("gamma", 1, {1.5, -2.0});
  const std::string x = d.xml();
  EXPECT_NE(x.find("<DataArray type=\"Float32\" Name=\"gamma\" format=\"binary\">\n          CAAAAAAAAAAAAMA/AAAAwA==\n"),
            std::string::npos) << x;
  EXPECT_NE(x.find("<DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" format=\"binary\">\n"
                   "          GAAAAAAAAAAAAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAA=\n"), std::string::npos) << x;
}

TEST(VtkXml, RefusesMismatchedArraysAndLinesAfterPolygons) {
  VtkDataset d;
  for (int i = 0; i < 3; ++i) d.add_point(Vec3(i, i * i, 0));
  d.add_cell(VtkCellType::kTriangle, {0, 1, 2});
  try {
    d.add_cell_array("cp", 1, {1.0, 2.0});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "VTK cell array 'cp' has 2 values for 1 cells of 1 component(s)");
  }
  try {
    d.add_cell(VtkCellType::kPolyLine, {0, 1});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "VTK PolyData: a polyline after a polygon (add the lines first)");
  }
  EXPECT_THROW(d.add_cell(VtkCellType::kHexahedron, {0, 1, 2, 0, 1, 2, 0, 1}), Error);
  EXPECT_THROW(d.add_cell(VtkCellType::kTriangle, {0, 1, 3}), Error);
  EXPECT_EQ(d.cells(), 1u);
}

TEST(VtkXml, UnstructuredGridAndSeriesText) {
  VtkDataset g(VtkDataset::Kind::kUnstructuredGrid);
  for (int k = 0; k < 8; ++k) g.add_point(Vec3(k & 1, (k >> 1) & 1, k >> 2));
  g.add_cell(VtkCellType::kHexahedron, {0, 1, 3, 2, 4, 5, 7, 6});
  const std::string x = g.xml();
  EXPECT_NE(x.find("<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">"), std::string::npos);
  EXPECT_NE(x.find("<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">\n          "
                   + base64_encode("\x01\0\0\0\0\0\0\0\x0c", 9) + "\n"), std::string::npos);
  EXPECT_STREQ(g.extension(), ".vtu");
  VtkSeries s;
  s.add(0.025, "wake_000010.vtu");
  s.add(0.05, "a&b.vtu");
  EXPECT_EQ(s.xml(),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "  <Collection>\n"
            "    <DataSet timestep=\"0.025\" group=\"\" part=\"0\" file=\"wake_000010.vtu\"/>\n"
            "    <DataSet timestep=\"0.05\" group=\"\" part=\"0\" file=\"a&amp;b.vtu\"/>\n"
            "  </Collection>\n"
            "</VTKFile>\n");
}
