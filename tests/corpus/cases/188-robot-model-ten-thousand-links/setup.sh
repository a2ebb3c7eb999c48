# a URDF with 10,000 fixed links below the last arm link: too big to ship, made here
{
  sed '/<\/robot>/d' "$CASE_DIR/../../../../models/arm6.urdf"
  i=0; parent=wrist3_link
  while [ $i -lt 10000 ]; do
    printf '<link name="extra%d"/><joint name="extra%d_joint" type="fixed"><parent link="%s"/><child link="extra%d"/></joint>\n' $i $i $parent $i
    parent=extra$i; i=$((i + 1))
  done
  echo '</robot>'
} > job/arm.urdf
