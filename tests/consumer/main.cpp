// The smallest use of crass: one include, one filter, every parameter at its default.
#include <crass/filters/cavity_filling.h>

#include <cmath>
#include <cstdio>

int
main()
{
  // A square grid of 100 x 100 points with a hole of radius 8 in the middle.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      if (std::hypot(i - 50.0, j - 50.0) < 8.0)
        continue;
      pcl::PointNormal p;
      p.x = float(i);
      p.y = float(j);
      p.z = 0.0f;
      p.normal_x = p.normal_y = 0.0f;
      p.normal_z = 1.0f;
      cloud->push_back(p);
    }

  crass::CavityFilling<pcl::PointNormal> f;
  f.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> out;
  f.filter(out);

  std::printf("input %zu, output %zu, cavities %zu\n", cloud->size(), out.size(), f.getReport().size());
  // The hole (about 200 points) must have been filled.
  return out.size() >= cloud->size() + 150 ? 0 : 1;
}
