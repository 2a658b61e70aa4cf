using System;
using System.Numerics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Tangent-space normal maps and height (bump) maps applied in the sphere's tangent frame, each decoded in the colour space
    /// it states (a data map is linear; a normal map an Octane graph reads at gamma 2.2 is drawn so). Bump heights are metres, as
    /// Octane's bumpHeight is: the slope is the height gradient in UV over the surface length of one unit of UV on a 10 cm ball.
    /// </summary>
    internal sealed class NormalPerturbation
    {
        private readonly TextureSampler? m_Normal;
        private readonly float m_Strength;
        private readonly bool m_FlipGreen;
        private readonly TextureSampler? m_Bump;
        private readonly float m_BumpHeight;

        public NormalPerturbation(NormalMapInput? normal, BumpInput? bump, PreviewContext context)
        {
            if (normal != null && !context.LeftOut(normal.Texture))
            {
                m_Normal = new TextureSampler(normal.Texture.With(normal.Texture.ColorSpace, TextureChannel.Default), context);
                m_Strength = normal.Strength;
                m_FlipGreen = normal.Convention == NormalConvention.DirectX;
            }
            if (bump != null && bump.Height != 0 && !context.LeftOut(bump.Texture))
            {
                m_Bump = new TextureSampler(bump.Texture, context);
                m_BumpHeight = bump.Height;
            }
        }

        /// <summary>The shading normal at <paramref name="p"/>: the sphere's, tilted by the normal map and then the bump map.</summary>
        public Vector3 Normal(in SurfacePoint p)
        {
            var n = p.GeometricNormal;
            if (m_Normal != null && !m_Normal.IsPlaceholder)
            {
                var c = m_Normal.Color(p.U, p.V);
                var x = (2 * c.X - 1) * m_Strength;
                var y = (2 * c.Y - 1) * m_Strength * (m_FlipGreen ? -1 : 1);
                var z = Math.Max(2 * c.Z - 1, 0.01f);
                n = Vector3.Normalize(p.Tangent * x + p.Bitangent * y + n * z);
            }
            if (m_Bump != null && !m_Bump.IsPlaceholder)
            {
                var slope = m_Bump.Slope(p.U, p.V);
                // Surface length of one unit of u (half a turn of longitude) and of v (half a turn of latitude).
                var lengthU = SwatchScene.SphereRadiusMetres * MathF.PI * Math.Max(p.CosLatitude, 0.05f);
                var lengthV = SwatchScene.SphereRadiusMetres * MathF.PI;
                var gradient = p.Tangent * (slope.X * m_BumpHeight / lengthU) + p.Bitangent * (slope.Y * m_BumpHeight / lengthV);
                n = Vector3.Normalize(n - gradient);
            }
            // A perturbed normal facing away from the camera would shade black: bend it back to the silhouette.
            var nv = Vector3.Dot(n, p.View);
            if (nv < 0.01f) n = Vector3.Normalize(n + p.View * (0.01f - nv));
            return n;
        }
    }
}
