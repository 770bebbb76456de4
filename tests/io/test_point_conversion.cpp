#include <crass/io/point_conversion.h>

#include <catch2/catch.hpp>

#include <cmath>

TEST_CASE("convertPoint keeps what both types have", "[point_conversion]")
{
  pcl::PointXYZRGBNormal rich;
  rich.x = 1.0f;
  rich.y = 2.0f;
  rich.z = 3.0f;
  rich.normal_x = 0.0f;
  rich.normal_y = 0.6f;
  rich.normal_z = 0.8f;
  rich.curvature = 0.25f;
  rich.r = 10;
  rich.g = 20;
  rich.b = 30;
  rich.a = 40;

  const auto plain = crass::convertPoint<pcl::PointNormal>(rich);
  CHECK(plain.getVector3fMap() == rich.getVector3fMap());
  CHECK(plain.getNormalVector3fMap() == rich.getNormalVector3fMap());
  CHECK(plain.curvature == 0.25f);

  const auto back = crass::convertPoint<pcl::PointXYZRGBNormal>(plain);
  CHECK(back.getVector3fMap() == rich.getVector3fMap());
  CHECK(back.getNormalVector3fMap() == rich.getNormalVector3fMap());
  CHECK((back.r == 255 && back.g == 255 && back.b == 255 && back.a == 255)); // no colour: white

  const auto same = crass::convertPoint<pcl::PointXYZRGBNormal>(rich);
  CHECK(same.rgba == rich.rgba);

  const auto xyz = crass::convertPoint<pcl::PointXYZ>(rich);
  CHECK(xyz.getVector3fMap() == rich.getVector3fMap());
  const auto unknown = crass::convertPoint<pcl::PointNormal>(xyz);
  CHECK(std::isnan(unknown.normal_x)); // no normal: NaN, as for a file without normals
}

TEST_CASE("convertCloud converts every point and keeps is_dense", "[point_conversion]")
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  cloud.resize(4);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud[i].x = float(i);
  cloud.is_dense = false;
  const auto out = crass::convertCloud<pcl::PointXYZRGBNormal>(cloud);
  REQUIRE(out.size() == 4);
  CHECK(out.width == 4);
  CHECK(out.height == 1);
  CHECK_FALSE(out.is_dense);
  CHECK(out[3].x == 3.0f);
}
