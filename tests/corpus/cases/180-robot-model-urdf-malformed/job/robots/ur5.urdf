<robot name="ur5"><link name="base_link">
