import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from events import *
d=get(sys.argv[1]); t=d['t']; legs_=sys.argv[2].split(',')
fore=['SF','SE','EF','EE','WF','WE']; hind=['IP','BFA','BFP','VA']
for leg in legs_:
    rg=d[leg+'_rg']; sl=d[leg+'_swing_law']; st=d[leg+'_stance']; z=d[leg+'_foot_z']; grf=d[leg+'_grf']
    p1=d[leg+'_pf1']; p2=d[leg+'_pf2']
    mus=fore if leg[1]=='F' else hind
    joints=['shoulder','elbow','wrist'] if leg[1]=='F' else ['hip','knee','ankle']
    rows=[]
    n=len(t)
    for i in range(1,n):
        if t[i]<2.5 or t[i]>t[-1]-1.2: continue
        if rg[i-1]<0<=rg[i]:   # flexor phase begins
            t0=t[i]
            k=i
            while k<n and rg[k]<=0.3: k+=1
            t1=t[k]
            # end of burst: rg falls below 0.3
            e=k
            while e<n and rg[e]>0.3: e+=1
            tend=t[e]
            # extensor start: rg crosses 0 downward
            x=e
            while x<n and rg[x]>=0: x+=1
            tx=t[x]
            # swing law start/end within [i, x+100]
            s=[j for j in range(i,min(n,x+100)) if sl[j]>0.5]
            ts0=t[s[0]] if s else np.nan; ts1=t[s[-1]] if s else np.nan
            # longest stance-flag gap (lift-off) in [i, x+100]
            gaps=[];j=i
            while j<min(n,x+100):
                if st[j]<0.5:
                    a=j
                    while j<n and st[j]<0.5: j+=1
                    gaps.append((t[j]-t[a],a,j))
                else: j+=1
            if gaps:
                g=max(gaps); tl=t[g[1]]; td=t[g[2]]; h=(z[g[1]:g[2]].max()-z[g[2]])*1000; th=t[g[1]+np.argmax(z[g[1]:g[2]])]
            else: tl=td=th=h=np.nan
            ss=s if s else [i]
            stim={m:np.mean(d['%s_%s_stim'%(leg,m)][ss]) for m in mus}
            ang={jn:(d['%s_%s_angle'%(leg,jn)][ss].max()-d['%s_%s_angle'%(leg,jn)][ss].min()) for jn in joints}
            load_at_sl=grf[s[0]] if s else np.nan
            # PF windows
            pf1on=[j for j in range(i,min(n,x+100)) if p1[j]>0.05]; pf2on=[j for j in range(i,min(n,x+100)) if p2[j]>0.05]
            rows.append(dict(t0=t0,req=t1-t0,burst_end=tend-t0,ext=tx-t0,sl0=ts0-t0,sl1=ts1-t0,lift=tl-t0,top=th-t0,td=td-t0,h=h,load=load_at_sl,
                 pf1=(t[pf1on[0]]-t0,t[pf1on[-1]]-t0) if pf1on else (np.nan,np.nan),pf2=(t[pf2on[0]]-t0,t[pf2on[-1]]-t0) if pf2on else (np.nan,np.nan),stim=stim,ang=ang))
    print(leg,'cycles',len(rows))
    if not rows: continue
    K=['req','burst_end','ext','sl0','sl1','lift','top','td','h','load']
    print('  times after RG flexor onset (s), mean [min,max]:')
    for k in K:
        v=np.array([r[k] for r in rows]); print('   %-9s %.3f [%.3f, %.3f]'%(k,np.nanmean(v),np.nanmin(v),np.nanmax(v)))
    print('   pf1 window %.3f-%.3f  pf2 window %.3f-%.3f'%(np.nanmean([r['pf1'][0] for r in rows]),np.nanmean([r['pf1'][1] for r in rows]),np.nanmean([r['pf2'][0] for r in rows]),np.nanmean([r['pf2'][1] for r in rows])))
    print('   mean stim in swing law:',' '.join('%s %.2f'%(m,np.mean([r['stim'][m] for r in rows])) for m in mus))
    print('   joint excursion in swing law (rad):',' '.join('%s %.3f'%(j,np.mean([r['ang'][j] for r in rows])) for j in joints))
